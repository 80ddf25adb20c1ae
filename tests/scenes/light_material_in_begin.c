/* glMaterial between glBegin and glEnd: per-vertex material changes on four
 * lit GL_QUAD_STRIP bands (front faces, one-sided lighting). Bands, top to
 * bottom: GL_DIFFUSE changes at every vertex pair (a hue ramp);
 * GL_AMBIENT_AND_DIFFUSE on GL_FRONT_AND_BACK likewise; GL_SHININESS goes
 * from 1 to 100 with a white specular (the normals lean so n.h differs
 * along the band); GL_EMISSION ramps up. A sphere drawn afterwards with no
 * material call of its own must use the last values set inside the
 * strips: the final diffuse, shininess and emission. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.3f, 0.4f, 1.0f, 0.0f}, white[4] = {1, 1, 1, 1};
    int band, i, j, k;
    scene_begin(128, 64, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 64.0, -100.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    for (band = 0; band < 4; band++) {
        GLfloat y0 = 49.0f - 15.0f * (GLfloat)band;
        if (band == 2)
            glMaterialfv(GL_FRONT, GL_SPECULAR, white);
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 10; i++) {
            GLfloat t = (GLfloat)i / 10.0f, m[4];
            m[0] = 0.5f + 0.45f * (GLfloat)cos(6.0 * t);
            m[1] = 0.5f + 0.45f * (GLfloat)cos(6.0 * t - 2.1);
            m[2] = 0.5f + 0.45f * (GLfloat)cos(6.0 * t + 2.1);
            m[3] = 1.0f;
            if (band == 0)
                glMaterialfv(GL_FRONT, GL_DIFFUSE, m);
            else if (band == 1)
                glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, m);
            else if (band == 2)
                glMaterialf(GL_FRONT, GL_SHININESS, 1.0f + 99.0f * t);
            else {
                m[0] = 0.5f * t; m[1] = 0.3f * t; m[2] = 0.1f + 0.2f * t;
                glMaterialfv(GL_FRONT, GL_EMISSION, m);
            }
            glNormal3f(0.3f * (t - 0.5f), 0.1f, 1.0f);
            glVertex2f(4.0f + 7.0f * (GLfloat)i, y0 + 12.0f);
            glNormal3f(0.3f * (t - 0.5f), -0.1f, 1.0f);
            glVertex2f(4.0f + 7.0f * (GLfloat)i, y0);
        }
        glEnd();
    }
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
                glNormal3fv(n);
                glVertex3f(102.0f + 24.0f * n[0], 32.0f + 24.0f * n[1], 24.0f * n[2]);
            }
        }
        glEnd();
    }
    return scene_end(argc, argv);
}
