/* lecture_two_sided.c: a sphere with its top cut off, so that through the opening we see its
 * inside, that is, the back faces of its polygons. Left: ordinary (one-sided) lighting, which
 * lights back faces as if they were front faces, with the outward normal, so the inside is
 * dark where it should be lit. Right: with GL_LIGHT_MODEL_TWO_SIDE, GL lights back faces
 * with the back material (orange here) and the reversed normal, so the inside looks right. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define PANEL 240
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

    example_begin(2 * PANEL, PANEL);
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

    /* Each side of a polygon can have its own material. */
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_colour);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_colour);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);

    /* Tip the opening towards the viewer. */
    glTranslatef(0.0f, 0.2f, -4.5f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);

    /* Left: one-sided lighting (the default): back faces get the front material and the
     * front normal, which points away from the viewer, so the inside is lit wrongly. */
    glViewport(0, 0, PANEL, PANEL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    draw_cut_sphere();

    /* Right: two-sided lighting: back faces use the back material and the negated normal. */
    glViewport(PANEL, 0, PANEL, PANEL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    draw_cut_sphere();

    return example_end(argc, argv, "lecture_two_sided");
}
