/* Directional against positional lights: three 48x48 panels, each a sphere
 * in front of a 20x20-quad back plane, with diffuse and specular
 * (shininess 20 on the sphere, 8 on the plane). The light is
 * (0.6, 0.6, 1.2, w) with w = 0 (directional: the plane is evenly lit),
 * then the point (0.6, 0.6, 1.2) given as w = 1 and as (1.2, 1.2, 2.4, 2),
 * a homogeneous position that must light the scene exactly like the w = 1
 * panel (the plane shows a falloff and a highlight near the light). */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat r, int slices, int stacks)
{
    int i, j, k;
    for (j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            double b = 2.0 * PI * i / slices;
            for (k = 1; k >= 0; k--) {
                double a = PI * ((double)(j + k) / stacks - 0.5);
                GLfloat n[3];
                n[0] = (GLfloat)(cos(a) * sin(b));
                n[1] = (GLfloat)sin(a);
                n[2] = (GLfloat)(cos(a) * cos(b));
                glNormal3fv(n);
                glVertex3f(r * n[0], r * n[1], r * n[2]);
            }
        }
        glEnd();
    }
}

static void plane(int n, GLfloat z)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)n;
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)(j + 1) / (GLfloat)n, z);
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)j / (GLfloat)n, z);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat pos[3][4] = {
        {0.6f, 0.6f, 1.2f, 0.0f}, {0.6f, 0.6f, 1.2f, 1.0f}, {1.2f, 1.2f, 2.4f, 2.0f}
    };
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    static const GLfloat dif[4] = {0.4f, 0.6f, 0.8f, 1.0f};
    static const GLfloat pdif[4] = {0.25f, 0.35f, 0.45f, 1.0f};
    static const GLfloat pspec[4] = {0.4f, 0.35f, 0.3f, 1.0f};
    int p;
    scene_begin(144, 48, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (p = 0; p < 3; p++) {
        glViewport(48 * p, 0, 48, 48);
        glLightfv(GL_LIGHT0, GL_POSITION, pos[p]);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        sphere(0.55f, 32, 16);
        glMaterialfv(GL_FRONT, GL_SPECULAR, pspec);
        glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, pdif);
        plane(20, -1.0f);
    }
    return scene_end(argc, argv);
}
