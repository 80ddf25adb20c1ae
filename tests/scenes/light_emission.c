/* The emission term. Left: emission alone (no light enabled, model ambient
 * 0), a constant disc whose alpha is still the material diffuse alpha, not
 * the emission alpha. Middle: emission plus a diffuse light, which adds to
 * it and saturates where the sum passes 1. Right: a negative emission,
 * which darkens the diffuse shading and clamps to 0 towards the terminator.
 * The middle sphere's emission is set with glMaterialiv. */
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
    static const GLfloat zero[4] = {0, 0, 0, 0};
    static const GLfloat em1[4] = {0.92f, 0.32f, 0.12f, 0.2f};
    static const GLint em2[4] = {0x26000000, 0x40100000, 0x13000000, 0};
    static const GLfloat em3[4] = {-0.3f, -0.5f, -0.2f, 1.0f};
    static const GLfloat dif[4] = {0.6f, 0.8f, 0.9f, 0.6f};
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    scene_begin(120, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 5.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.2f, 0.25f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_EMISSION, em1);
    sphere(0.0f, 32, 16);
    glEnable(GL_LIGHT0);
    glMaterialiv(GL_FRONT, GL_EMISSION, em2);
    sphere(2.0f, 32, 16);
    glMaterialfv(GL_FRONT, GL_EMISSION, em3);
    sphere(4.0f, 32, 16);
    return scene_end(argc, argv);
}
