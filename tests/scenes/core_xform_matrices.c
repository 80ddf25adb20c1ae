/* Explicit matrices and the matrix stack: glLoadMatrixf and glLoadMatrixd
 * (column-major, including a shear and a projective w row on the projection
 * side), glMultMatrixf and glMultMatrixd composed onto a translation, and
 * glPushMatrix/glPopMatrix nested three deep on the modelview stack plus a
 * push/pop on the projection stack, so a forgotten pop or a row-major mixup
 * moves the shapes. */
#include "scene.h"

static void quad(void)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(0.0f, 0.0f);
    glColor3f(0, 1, 0); glVertex2f(10.0f, 0.0f);
    glColor3f(0, 0, 1); glVertex2f(10.0f, 8.0f);
    glColor3f(1, 1, 0); glVertex2f(0.0f, 8.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat shear[16] = {
        1.0f, 0.25f, 0, 0,   0.5f, 1.0f, 0, 0,   0, 0, 1, 0,   4.0f, 3.0f, 0, 1
    };
    static const GLdouble rot90[16] = {
        0, 1, 0, 0,   -1, 0, 0, 0,   0, 0, 1, 0,   0, 0, 0, 1
    };
    static const GLfloat scale_x[16] = {
        1.5f, 0, 0, 0,   0, 0.75f, 0, 0,   0, 0, 1, 0,   0, 0, 0, 1
    };
    /* a w row that varies with x: gentle perspective in window space */
    static const GLdouble proj[16] = {
        2.0 / 83.0, 0, 0, 0.004,   0, 2.0 / 59.0, 0, 0,   0, 0, -1, 0,   -1, -1, 0, 1
    };
    scene_begin(83, 59, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadMatrixf(shear);
    quad();
    glPushMatrix();
    glTranslatef(40.0f, 5.0f, 0.0f);
    glMultMatrixd(rot90);
    quad();
    glPushMatrix();
    glMultMatrixf(scale_x);
    glTranslatef(12.0f, -30.0f, 0.0f);
    quad();
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(50.0f, 30.0f, 0.0f);
    quad();
    glPopMatrix();
    glPopMatrix();
    glTranslatef(22.0f, -22.0f, 0.0f);
    quad();
    glPopMatrix();
    glTranslatef(2.0f, 30.0f, 0.0f);
    quad();

    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadMatrixd(proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(64.0f, 40.0f, 0.0f);
    quad();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(6.0f, 10.0f, 0.0f);
    quad();
    return scene_end(argc, argv);
}
