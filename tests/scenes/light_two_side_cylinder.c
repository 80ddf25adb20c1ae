/* GL_LIGHT_MODEL_TWO_SIDE on an open cylinder (48 sides, no caps, outward
 * normals, counter-clockwise seen from outside), tilted so the inside of
 * the far wall shows through the open end nearest the viewer. Left:
 * two-sided lighting on, so the inside (back faces) uses the GL_BACK
 * material (blue, with its own specular and shininess) and the reversed
 * normal, and is lit. Right: two-sided lighting off, so the inside uses the
 * front material with the outward normal, which faces away from the light.
 * Depth test on, no culling. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void cylinder(int sides)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= sides; i++) {
        double b = 2.0 * PI * i / sides;
        GLfloat x = (GLfloat)sin(b), z = (GLfloat)cos(b);
        glNormal3f(x, 0.0f, z);
        glVertex3f(0.8f * x, 0.8f, 0.8f * z);
        glVertex3f(0.8f * x, -0.8f, 0.8f * z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.4f, 0.8f, 0.6f, 0.0f};
    static const GLfloat front_dif[4] = {0.9f, 0.55f, 0.2f, 1.0f};
    static const GLfloat back_dif[4] = {0.2f, 0.45f, 0.95f, 1.0f};
    static const GLfloat front_spec[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    static const GLfloat back_spec[4] = {0.8f, 0.8f, 0.6f, 1.0f};
    int p;
    scene_begin(128, 72, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.35, 1.35, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front_dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, front_spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back_dif);
    glMaterialfv(GL_BACK, GL_SPECULAR, back_spec);
    glMaterialf(GL_BACK, GL_SHININESS, 40.0f);
    for (p = 0; p < 2; p++) {
        glViewport(64 * p, 0, 64, 72);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, p == 0);
        cylinder(48);
    }
    return scene_end(argc, argv);
}
