/* The specular term alone at shininess 0, 1, 10, 50 and 128, left to right.
 * The material's ambient and diffuse are black, so each sphere shows only
 * max(n.h, 0)^shininess x light specular x material specular (h = L + (0,0,1)
 * normalized, infinite viewer), and nothing where n.L <= 0. Shininess 0
 * lights the whole lit hemisphere at full specular (0^0 counts as 1). The
 * shininess is set through each entry point: glMaterialf, glMateriali,
 * glMaterialfv, glMaterialiv, glMaterialf. Spheres of 40 x 20 quads. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, int slices, int stacks)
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
                glVertex3f(cx + 0.9f * n[0], 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat black[4] = {0, 0, 0, 1};
    static const GLfloat mspec[4] = {0.95f, 0.95f, 1.0f, 1.0f};
    static const GLfloat lspec[4] = {1.0f, 0.9f, 0.72f, 1.0f};
    static const GLfloat dir[4] = {-0.5f, 0.6f, 1.0f, 0.0f};
    static const GLfloat shin10 = 10.0f;
    static const GLint shin50 = 50;
    scene_begin(160, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 9.0, -1.25, 1.25, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_SPECULAR, lspec);
    glMaterialfv(GL_FRONT, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspec);
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
    sphere(0.0f, 40, 20);
    glMateriali(GL_FRONT, GL_SHININESS, 1);
    sphere(2.0f, 40, 20);
    glMaterialfv(GL_FRONT, GL_SHININESS, &shin10);
    sphere(4.0f, 40, 20);
    glMaterialiv(GL_FRONT, GL_SHININESS, &shin50);
    sphere(6.0f, 40, 20);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    sphere(8.0f, 40, 20);
    return scene_end(argc, argv);
}
