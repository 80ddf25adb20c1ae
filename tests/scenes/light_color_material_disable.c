/* What glColorMaterial leaves behind. Left: GL_COLOR_MATERIAL tracking
 * GL_DIFFUSE (GL_FRONT) with per-vertex colours from blue at the bottom to
 * orange at the top. Second: drawn after glDisable(GL_COLOR_MATERIAL) with
 * a new glColor (green) and no material call: the diffuse keeps the last
 * tracked colour (orange), and the green has no effect on lighting. Third:
 * a purple glColor is set while disabled, then glColorMaterial(GL_FRONT,
 * GL_EMISSION) and glEnable(GL_COLOR_MATERIAL) with no further glColor:
 * enabling makes the emission track the current colour at once, so the
 * sphere glows purple over its orange diffuse. Right: disabled again with no
 * other change: orange diffuse plus purple emission are both kept. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, int colors)
{
    int i, j, k;
    for (j = 0; j < 16; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 32; i++) {
            double b = 2.0 * PI * i / 32;
            for (k = 1; k >= 0; k--) {
                double a = PI * ((double)(j + k) / 16 - 0.5);
                GLfloat n[3];
                n[0] = (GLfloat)(cos(a) * sin(b));
                n[1] = (GLfloat)sin(a);
                n[2] = (GLfloat)(cos(a) * cos(b));
                if (colors) {
                    GLfloat t = (GLfloat)(j + k) / 16.0f;
                    glColor3f(0.2f + 0.75f * t, 0.3f + 0.25f * t, 0.9f - 0.8f * t);
                }
                glNormal3fv(n);
                glVertex3f(cx + 0.9f * n[0], 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    scene_begin(160, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 7.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    sphere(0.0f, 1);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.1f, 0.9f, 0.2f);
    sphere(2.0f, 0);
    glColor3f(0.35f, 0.0f, 0.4f);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    sphere(4.0f, 0);
    glDisable(GL_COLOR_MATERIAL);
    sphere(6.0f, 0);
    return scene_end(argc, argv);
}
