/* lecture_material.c: a material is the set of reflection coefficients of a surface, one
 * colour per term of the lighting model. The lecture's material, ambient 0.2 (grey),
 * diffuse {1, 0.8, 0}, specular 1 (white) and shininess 100, gives a yellow-gold plastic
 * look: a saturated diffuse body colour with small, sharp highlights in the light's colour.
 * Shown on a sphere and a torus under one white light. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define WIDTH 400
#define HEIGHT 240
#define SLICES 64
#define STACKS 40

/* The material of the lecture. */
static const GLfloat mat_ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
static const GLfloat mat_diffuse[4] = {1.0f, 0.8f, 0.0f, 1.0f};
static const GLfloat mat_specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
static const GLfloat mat_shininess = 100.0f;

/* One white light above, to the left and in front; plus some ambient light. */
static const GLfloat light_position[4] = {-2.0f, 3.0f, 4.0f, 0.0f}; /* directional */
static const GLfloat global_ambient[4] = {0.4f, 0.4f, 0.4f, 1.0f};

/* A unit sphere (poles on the y axis); the normal at a point is the point itself. */
static void draw_sphere(void)
{
    int i, j, k;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * j / SLICES;
            for (k = 1; k >= 0; k--) {
                double lat = PI * ((double)(i + k) / STACKS - 0.5);
                double x = cos(lat) * sin(lon), y = sin(lat), z = cos(lat) * cos(lon);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
        glEnd();
    }
}

/* A torus around the z axis (ring radius 0.8, tube radius 0.3); its normal points from the
 * centre of the tube's circular cross-section to the surface. */
static void draw_torus(void)
{
    const double ring = 0.8, tube = 0.3;
    int i, j, k;
    for (i = 0; i < SLICES; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= STACKS; j++) {
            double v = 2.0 * PI * j / STACKS;
            for (k = 0; k <= 1; k++) {
                double u = 2.0 * PI * (i + k) / SLICES, r = ring + tube * cos(v);
                glNormal3d(cos(u) * cos(v), sin(u) * cos(v), sin(v));
                glVertex3d(r * cos(u), r * sin(u), tube * sin(v));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const double aspect = (double)WIDTH / HEIGHT, znear = 2.0;
    const double top = znear * tan(30.0 * PI / 360.0); /* 30 degree vertical view */

    example_begin(WIDTH, HEIGHT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position); /* eye coordinates */
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);

    /* The material applies to everything drawn until it is changed. */
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, mat_shininess);

    glTranslatef(0.0f, 0.0f, -5.0f);
    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    draw_sphere();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2f, 0.0f, 0.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    draw_torus();
    glPopMatrix();

    return example_end(argc, argv, "lecture_material");
}
