/* lecture_ambient.c: ambient light alone. Ambient light models light that has bounced around
 * the scene so often that it arrives from every direction equally: its reflected intensity
 * I_a * rho_a does not depend on the normal, so every point of an object gets the same
 * colour and a sphere and a torus look like flat cut-out silhouettes (left). For
 * comparison the right panel adds a diffuse light, whose shading reveals the shape. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define PANEL_W 240
#define PANEL_H 240
#define SLICES 40
#define STACKS 24

static const GLfloat ambient_light[4] = {0.55f, 0.55f, 0.55f, 1.0f};
static const GLfloat diffuse_light[4] = {0.6f, 0.6f, 0.6f, 1.0f};
static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
static const GLfloat light_dir[4] = {-1.0f, 1.0f, 1.0f, 0.0f};
static const GLfloat sphere_colour[4] = {0.9f, 0.6f, 0.2f, 1.0f};
static const GLfloat torus_colour[4] = {0.3f, 0.6f, 0.9f, 1.0f};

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

/* A torus around the z axis: ring radius 1, tube radius 0.35; the normal points from the
 * centre of the tube's cross-section to the surface. */
static void draw_torus(void)
{
    const double ring = 1.0, tube = 0.35;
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

static void draw_scene(void)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_colour);
    glPushMatrix();
    glTranslatef(-0.9f, 0.5f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f); /* uniform scale: GL_NORMALIZE keeps the normals unit */
    draw_sphere();
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, torus_colour);
    glPushMatrix();
    glTranslatef(0.5f, -0.5f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    draw_torus();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const double znear = 2.0, top = znear * tan(40.0 * PI / 360.0); /* 40 degree view */

    example_begin(2 * PANEL_W, PANEL_H);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, znear, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Only GL_LIGHT0's ambient part, and no global ambient, so nothing else contributes. */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient_light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glTranslatef(0.0f, 0.0f, -6.0f);

    /* Left: ambient light alone. */
    glViewport(0, 0, PANEL_W, PANEL_H);
    draw_scene();

    /* Right: the same ambient light plus a diffuse part, for comparison. */
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse_light);
    glViewport(PANEL_W, 0, PANEL_W, PANEL_H);
    draw_scene();

    return example_end(argc, argv, "lecture_ambient");
}
