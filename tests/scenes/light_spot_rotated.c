/* Spot directions are transformed by the upper 3x3 of the modelview current
 * at the glLightfv(GL_SPOT_DIRECTION) call (as a direction, not with the
 * inverse transpose) and normalized. Both spots use the default direction
 * (0, 0, -1). LIGHT0 (warm) gets its position and direction under a
 * 35-degree rotation about x and then a 40-degree rotation about z; LIGHT1
 * (cool) under a non-uniform scale of 3 in y after a 20-degree rotation
 * about x, which tilts its direction to (0, 3 sin 20, -cos 20) normalized.
 * The modelview is reset and a slight rotation applied before a 64x32-quad
 * plane is drawn, so the spots land off-centre as elongated ellipses. */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLfloat down[3] = {0.0f, 0.0f, -1.0f};
    static const GLfloat pos0[4] = {-0.8f, 0.0f, 1.0f, 1.0f}, pos1[4] = {1.2f, -0.1f, 0.3f, 1.0f};
    static const GLfloat warm[4] = {1.0f, 0.75f, 0.4f, 1.0f}, cool[4] = {0.4f, 0.7f, 1.0f, 1.0f};
    int i, j;
    scene_begin(128, 64, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLoadIdentity();
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 0.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLoadIdentity();
    glScalef(1.0f, 3.0f, 1.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 25.0f);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glLoadIdentity();
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < 32; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 64; i++) {
            GLfloat x = -2.0f + 0.0625f * (GLfloat)i;
            glVertex3f(x, -1.0f + 0.0625f * (GLfloat)(j + 1), 0.0f);
            glVertex3f(x, -1.0f + 0.0625f * (GLfloat)j, 0.0f);
        }
        glEnd();
    }
    return scene_end(argc, argv);
}
