/* lecture_shading_styles.c: one torus drawn four ways, the classic progression of a lecture
 * on shading. Top left: wireframe (every edge, hidden or not). Top right: hidden-line removal
 * (only the edges of visible faces). Bottom left: flat shading (one colour per face).
 * Bottom right: smooth (Gouraud) shading (colours computed at the vertices and interpolated
 * across each face). */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define PANEL_W 240
#define PANEL_H 160

/* The torus: a tube of radius TUBE_R swept around a circle of radius RING_R. */
#define RING_R 1.0
#define TUBE_R 0.45
#define RING_SEGMENTS 24
#define TUBE_SEGMENTS 12

static const GLfloat background[4] = {0.15f, 0.15f, 0.15f, 1.0f};
static const GLfloat line_colour[3] = {0.95f, 0.95f, 0.85f};
static const GLfloat light_dir[4] = {1.0f, 1.0f, 1.5f, 0.0f}; /* w = 0: directional */
static const GLfloat surface[4] = {0.25f, 0.55f, 0.9f, 1.0f};
static const GLfloat highlight[4] = {0.6f, 0.6f, 0.6f, 1.0f};

/* A point of the torus at ring angle u and tube angle v. The normal is analytic: the unit
 * vector from the centre of the tube's circular cross-section to the point. */
static void torus_vertex(double u, double v)
{
    double nx = cos(u) * cos(v), ny = sin(u) * cos(v), nz = sin(v);
    double ring = RING_R + TUBE_R * cos(v);
    glNormal3d(nx, ny, nz);
    glVertex3d(ring * cos(u), ring * sin(u), TUBE_R * nz);
}

/* The torus as quads, counter-clockwise when seen from outside (so they face outwards). */
static void draw_torus(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = 0; i < RING_SEGMENTS; i++) {
        double u0 = 2.0 * PI * i / RING_SEGMENTS, u1 = 2.0 * PI * (i + 1) / RING_SEGMENTS;
        for (j = 0; j < TUBE_SEGMENTS; j++) {
            double v0 = 2.0 * PI * j / TUBE_SEGMENTS, v1 = 2.0 * PI * (j + 1) / TUBE_SEGMENTS;
            torus_vertex(u0, v0);
            torus_vertex(u1, v0);
            torus_vertex(u1, v1);
            torus_vertex(u0, v1);
        }
    }
    glEnd();
}

/* Selects panel (column, row) of the 2 x 2 grid, row 0 at the top. */
static void panel(int column, int row)
{
    glViewport(column * PANEL_W, (1 - row) * PANEL_H, PANEL_W, PANEL_H);
}

int main(int argc, char **argv)
{
    const double aspect = (double)PANEL_W / PANEL_H, znear = 2.0;
    const double top = znear * tan(30.0 * PI / 360.0); /* 30 degree vertical field of view */

    example_begin(2 * PANEL_W, 2 * PANEL_H);
    glEnable(GL_DEPTH_TEST);
    glClearColor(background[0], background[1], background[2], background[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 20.0);

    /* The light is given with an identity modelview, so it is fixed relative to the eye. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, surface);
    glMaterialfv(GL_FRONT, GL_SPECULAR, highlight);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    /* The camera: back off 5 units and tip the torus towards the viewer. */
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);

    /* 1. Wireframe: rasterize only the edges of the polygons; nothing hides anything. */
    panel(0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3fv(line_colour);
    draw_torus();

    /* 2. Hidden-line: first fill the polygons with the background colour, only to set the
     * depth buffer, then draw the edges over them. Polygon offset pushes the fill a little
     * deeper so that the edges of visible faces win the depth test against their own face,
     * while edges behind the surface still lose. */
    panel(1, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3fv(background);
    draw_torus();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3fv(line_colour);
    draw_torus();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* 3. Flat shading: lighting is computed per vertex, and GL_FLAT paints each polygon with
     * the colour of one of its vertices (the last one of each quad), so the facets show. */
    panel(0, 1);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    draw_torus();

    /* 4. Smooth (Gouraud) shading: the vertex colours are interpolated across each face. */
    panel(1, 1);
    glShadeModel(GL_SMOOTH);
    draw_torus();

    return example_end(argc, argv, "lecture_shading_styles");
}
