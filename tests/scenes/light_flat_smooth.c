/* Flat against smooth shading of a lit, coarsely faceted sphere (12 slices
 * x 6 stacks, GL_QUAD_STRIP bands with the analytic vertex normals). Left:
 * GL_SMOOTH, Gouraud interpolation of the per-vertex lit colours, with
 * a specular highlight (shininess 20) that shows the quads' diagonal
 * split. Right: GL_FLAT, each quad takes the lit colour of its provoking
 * vertex (the last of the quad in a strip) and the pole triangles likewise,
 * so the facets show. Two directional lights: a warm key light and a
 * dim blue fill from the lower right. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat r, int slices, int stacks)
{
    int i, j, k;
    for (j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            double b = 2.0 * PI * i / slices + 0.3;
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

int main(int argc, char **argv)
{
    static const GLfloat key[4] = {-0.5f, 0.6f, 1.0f, 0.0f}, fill[4] = {0.8f, -0.5f, 0.5f, 0.0f};
    static const GLfloat warm[4] = {1.0f, 0.9f, 0.75f, 1.0f}, blue[4] = {0.1f, 0.15f, 0.45f, 1.0f};
    static const GLfloat dif[4] = {0.75f, 0.7f, 0.65f, 1.0f}, spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    int p;
    scene_begin(128, 64, OSMESA_RGBA);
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
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    for (p = 0; p < 2; p++) {
        glViewport(64 * p, 0, 64, 64);
        glShadeModel(p ? GL_FLAT : GL_SMOOTH);
        sphere(0.9f, 12, 6);
    }
    return scene_end(argc, argv);
}
