/* lecture_culling.c: back-face culling discards polygons by which way they face on the
 * screen, before they are rasterized. The same cut-open sphere (outside blue, inside orange
 * through two-sided lighting) is drawn three times. Left: glCullFace(GL_BACK), the usual
 * setting, which removes the faces turned away from the viewer: on a closed object exactly
 * the hidden ones, but here the inside vanishes too. Middle: glCullFace(GL_FRONT) keeps only
 * the back faces, so we look through the outside at the inside. Right: no culling. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define PANEL 160
#define SLICES 48
#define STACKS 32
#define CUT_LATITUDE (PI / 6.0) /* the sphere is kept below 30 degrees north */

static const GLfloat front_colour[4] = {0.3f, 0.5f, 0.9f, 1.0f}; /* outside: blue */
static const GLfloat back_colour[4] = {0.95f, 0.55f, 0.15f, 1.0f}; /* inside: orange */
static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
static const GLfloat light_dir[4] = {-0.5f, 1.0f, 1.0f, 0.0f};

/* A unit sphere from the south pole up to CUT_LATITUDE, poles on the y axis; the normal at a
 * point is the point itself (outwards), and the quads are counter-clockwise from outside. */
static void draw_cut_sphere(void)
{
    int i, j, k;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * j / SLICES;
            for (k = 1; k >= 0; k--) {
                double lat = -0.5 * PI + (CUT_LATITUDE + 0.5 * PI) * (i + k) / STACKS;
                double x = cos(lat) * sin(lon), y = sin(lat), z = cos(lat) * cos(lon);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const double znear = 2.0, top = znear * tan(30.0 * PI / 360.0); /* 30 degree view */

    example_begin(3 * PANEL, PANEL);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, znear, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, light_dir); /* eye coordinates */
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);

    /* A front and a back material, to tell the two sides apart. */
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_colour);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_colour);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);

    /* Tip the opening towards the viewer. */
    glTranslatef(0.0f, 0.2f, -4.5f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);

    /* Front and back are decided by the winding on the screen: counter-clockwise polygons
     * are front faces (glFrontFace(GL_CCW), the default). */
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_CULL_FACE);

    /* Left: cull back faces; only the outside that faces us is left. */
    glViewport(0, 0, PANEL, PANEL);
    glCullFace(GL_BACK);
    draw_cut_sphere();

    /* Middle: cull front faces; only the faces turned away from us are left, so we see
     * the inside of the far wall through the missing near wall. */
    glViewport(PANEL, 0, PANEL, PANEL);
    glCullFace(GL_FRONT);
    draw_cut_sphere();

    /* Right: no culling; the depth test alone sorts out what is visible. */
    glViewport(2 * PANEL, 0, PANEL, PANEL);
    glDisable(GL_CULL_FACE);
    draw_cut_sphere();

    return example_end(argc, argv, "lecture_culling");
}
