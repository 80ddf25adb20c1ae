/* The alpha of a lit colour, visible in the alpha channel (the clear alpha
 * is 0). It is the diffuse alpha of the material for the face, never the
 * ambient, specular or emission alpha (set here to 0.9, 0.1 and 0.6).
 * Bottom row: spheres with material diffuse alpha 0.2, 0.45, 0.8 and 1.
 * Top row: GL_COLOR_MATERIAL tracking GL_DIFFUSE with a per-vertex glColor4
 * whose alpha runs from 0 at the bottom of the sphere to 1 at the top;
 * GL_COLOR_MATERIAL tracking GL_AMBIENT with glColor alpha 0.1 (ignored:
 * the alpha stays the material diffuse alpha 0.6); a clockwise quad under
 * two-sided lighting, whose alpha is the back diffuse alpha 0.35; and an
 * unlit quad, whose alpha is simply the glColor alpha 0.72. Both quads
 * go from x0 to x1 and up, so the first one (x0 > x1) winds clockwise. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, GLfloat cy, int track)
{
    int i, j, k;
    for (j = 0; j < 12; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 24; i++) {
            double b = 2.0 * PI * i / 24;
            for (k = 1; k >= 0; k--) {
                double a = PI * ((double)(j + k) / 12 - 0.5);
                GLfloat n[3];
                n[0] = (GLfloat)(cos(a) * sin(b));
                n[1] = (GLfloat)sin(a);
                n[2] = (GLfloat)(cos(a) * cos(b));
                if (track)
                    glColor4f(0.3f + 0.6f * (GLfloat)i / 24.0f, 0.8f, 0.4f, 0.5f + 0.5f * n[1]);
                glNormal3fv(n);
                glVertex3f(cx + 0.85f * n[0], cy + 0.85f * n[1], 0.85f * n[2]);
            }
        }
        glEnd();
    }
}

static void quad(GLfloat x0, GLfloat x1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, 1.2f);
    glVertex2f(x1, 1.2f);
    glVertex2f(x1, 2.8f);
    glVertex2f(x0, 2.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 0.9f}, spec[4] = {0.5f, 0.5f, 0.5f, 0.1f};
    static const GLfloat em[4] = {0.1f, 0.0f, 0.1f, 0.6f}, back[4] = {0.2f, 0.3f, 0.9f, 0.35f};
    static const GLfloat dif[4] = {0.5f, 0.7f, 0.9f, 0.6f};
    static const GLfloat alpha[4] = {0.2f, 0.45f, 0.8f, 1.0f};
    int c;
    scene_begin(128, 64, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 7.0, -1.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_EMISSION, em);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    for (c = 0; c < 4; c++) {
        GLfloat d[4] = {0.8f, 0.6f, 0.3f, 0.0f};
        d[3] = alpha[c];
        glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
        sphere(2.0f * (GLfloat)c, 0.0f, 0);
    }
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    sphere(0.0f, 2.0f, 1);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glColorMaterial(GL_FRONT, GL_AMBIENT);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.9f, 0.3f, 0.2f, 0.1f);
    sphere(2.0f, 2.0f, 0);
    glDisable(GL_COLOR_MATERIAL);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glNormal3f(0.0f, 0.0f, -1.0f);
    quad(4.8f, 3.2f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glDisable(GL_LIGHTING);
    glColor4f(0.92f, 0.8f, 0.2f, 0.72f);
    quad(5.2f, 6.8f);
    return scene_end(argc, argv);
}
