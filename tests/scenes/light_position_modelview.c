/* Light positions are transformed by the modelview current at the
 * glLightfv(GL_POSITION) call and then stay fixed in eye space. LIGHT0
 * (white) is the default direction (0, 0, 1, 0) given under a 70-degree
 * rotation about y and a scale of 3 (the direction must still be unit
 * length); LIGHT1 (red, positional) is (0.5, 0, 0, 1) given under a
 * translation and a 45-degree rotation about z. The modelview is then
 * reloaded with a camera tilt of 30 degrees about x, and LIGHT2 (blue,
 * directional +y) is given under that camera, so it tilts with the scene.
 * Drawn: three spheres over a tessellated floor, depth test on. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, GLfloat r, int slices, int stacks)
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
                glVertex3f(cx + r * n[0], r * n[1], r * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir0[4] = {0, 0, 1, 0}, pos1[4] = {0.5f, 0, 0, 1}, dir2[4] = {0, 1, 0, 0};
    static const GLfloat red[4] = {0.9f, 0.2f, 0.1f, 1}, blue[4] = {0.1f, 0.25f, 0.8f, 1};
    int i, j;
    scene_begin(144, 72, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glLoadIdentity();
    glRotatef(70.0f, 0.0f, 1.0f, 0.0f);
    glScalef(3.0f, 3.0f, 3.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, dir0);
    glLoadIdentity();
    glTranslatef(-1.5f, 1.0f, 1.0f);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.4f);
    glLoadIdentity();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT2, GL_POSITION, dir2);
    glLightfv(GL_LIGHT2, GL_DIFFUSE, blue);
    for (i = 0; i < 3; i++)
        sphere(-2.0f + 2.0f * (GLfloat)i, 0.7f, 32, 16);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < 8; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 24; i++) {
            GLfloat x = -3.0f + 0.25f * (GLfloat)i;
            glVertex3f(x, -0.7f, 2.0f - 0.5f * (GLfloat)j);
            glVertex3f(x, -0.7f, 2.0f - 0.5f * (GLfloat)(j + 1));
        }
        glEnd();
    }
    return scene_end(argc, argv);
}
