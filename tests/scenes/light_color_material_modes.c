/* glColorMaterial in each of its five modes, left to right: GL_AMBIENT,
 * GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE (face
 * GL_FRONT). Every sphere carries the same per-vertex glColor, a smooth
 * red/green/blue pattern over the sphere, which replaces only the tracked
 * material property; the others keep a grey base material (ambient 0.2,
 * diffuse 0.5, specular 0.4, shininess 15) that is reset after each sphere
 * because disabling GL_COLOR_MATERIAL leaves the last tracked colour in
 * the material. The light has ambient, diffuse and specular parts. */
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
                glColor3f(0.55f + 0.45f * n[0], 0.55f + 0.45f * n[1], 0.3f + 0.6f * n[2] * n[2]);
                glNormal3fv(n);
                glVertex3f(cx + 0.9f * n[0], 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLenum modes[5] = {
        GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE
    };
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1}, dif[4] = {0.5f, 0.5f, 0.5f, 1};
    static const GLfloat spec[4] = {0.4f, 0.4f, 0.4f, 1}, em[4] = {0, 0, 0, 1};
    static const GLfloat lamb[4] = {0.4f, 0.4f, 0.4f, 1}, dir[4] = {-0.5f, 0.6f, 1.0f, 0};
    int m;
    scene_begin(160, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 9.0, -1.25, 1.25, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
    for (m = 0; m < 5; m++) {
        glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT, GL_EMISSION, em);
        glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
        glColorMaterial(GL_FRONT, modes[m]);
        glEnable(GL_COLOR_MATERIAL);
        sphere(2.0f * (GLfloat)m, 32, 16);
        glDisable(GL_COLOR_MATERIAL);
    }
    return scene_end(argc, argv);
}
