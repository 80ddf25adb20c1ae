/* lecture_generic_shapes.c: the generic shapes, each tessellated from its parametric form
 * P(u, v) with the exact normal n(u, v) of the surface at every vertex, smooth shaded:
 * the sphere, the tapered cylinder (a truncated cone, top radius TAPER times the base
 * radius) and the cone (taper 0). All have radius 1 at the base and height 2, axis up. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define PANEL_W 160
#define PANEL_H 200
#define SLICES 40 /* steps in u, around the axis */
#define STACKS 24 /* steps in v, along the axis or from pole to pole */
#define HEIGHT 2.0
#define TAPER 0.5

static const GLfloat colours[3][4] = {
    {0.9f, 0.35f, 0.3f, 1.0f}, {0.35f, 0.75f, 0.4f, 1.0f}, {0.3f, 0.5f, 0.95f, 1.0f}};
static const GLfloat specular[4] = {0.5f, 0.5f, 0.5f, 1.0f};
static const GLfloat light_dir[4] = {-1.0f, 1.5f, 2.0f, 0.0f};

/* The sphere: P(u, v) = (cos v sin u, sin v, cos v cos u), u in [0, 2 pi] around, latitude
 * v in [-pi/2, pi/2]; the normal is n(u, v) = P(u, v). */
static void draw_sphere(void)
{
    int i, j, k;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double u = 2.0 * PI * j / SLICES;
            for (k = 1; k >= 0; k--) {
                double v = PI * ((double)(i + k) / STACKS - 0.5);
                double x = cos(v) * sin(u), y = sin(v), z = cos(v) * cos(u);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
        glEnd();
    }
}

/* A flat disc of radius r at height y facing up (+1) or down (-1): a cap. */
static void draw_disc(double r, double y, double facing)
{
    int j;
    glNormal3d(0.0, facing, 0.0);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(0.0, y, 0.0);
    for (j = 0; j <= SLICES; j++) {
        double u = 2.0 * PI * j / SLICES * facing; /* counter-clockwise seen from outside */
        glVertex3d(r * sin(u), y, r * cos(u));
    }
    glEnd();
}

/* The tapered cylinder: radius r(v) = 1 + (s - 1) v, v in [0, 1] from base to top,
 *   P(u, v) = (r(v) sin u, H v - H/2, r(v) cos u).
 * The normal is the gradient of sqrt(x^2 + z^2) - r(v): n(u, v) = (sin u, (1 - s)/H, cos u)
 * (normalized below); it tilts upwards as the side leans in. s = 0 gives the cone, whose
 * apex gets one normal per u, so the shading stays smooth up to the tip. */
static void draw_tapered_cylinder(double s)
{
    const double ny = (1.0 - s) / HEIGHT, len = sqrt(1.0 + ny * ny);
    int i, j, k;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double u = 2.0 * PI * j / SLICES;
            for (k = 1; k >= 0; k--) {
                double v = (double)(i + k) / STACKS, r = 1.0 + (s - 1.0) * v;
                glNormal3d(sin(u) / len, ny / len, cos(u) / len);
                glVertex3d(r * sin(u), HEIGHT * v - HEIGHT / 2.0, r * cos(u));
            }
        }
        glEnd();
    }
    draw_disc(1.0, -HEIGHT / 2.0, -1.0);
    if (s > 0.0)
        draw_disc(s, HEIGHT / 2.0, 1.0);
}

int main(int argc, char **argv)
{
    const double aspect = (double)PANEL_W / PANEL_H, znear = 2.0;
    const double top = znear * tan(35.0 * PI / 360.0); /* 35 degree vertical view */
    int shape;

    example_begin(3 * PANEL_W, PANEL_H);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, light_dir); /* eye coordinates */
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    /* Look slightly down on the shapes, so the tops show. */
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    for (shape = 0; shape < 3; shape++) {
        glViewport(shape * PANEL_W, 0, PANEL_W, PANEL_H);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[shape]);
        if (shape == 0)
            draw_sphere();
        else
            draw_tapered_cylinder(shape == 1 ? TAPER : 0.0);
    }
    return example_end(argc, argv, "lecture_generic_shapes");
}
