/* Modelview transforms in single precision: glTranslatef, glRotatef about the
 * z axis, about an oblique axis (which is normalised) and about x, glScalef
 * with non-uniform and negative factors, composed in different orders on the
 * same smooth coloured triangle so that order matters. The projection is a
 * centred glOrtho on a 96x72 window. */
#include "scene.h"

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0.0f, 0.0f);
    glColor3f(0, 1, 0); glVertex2f(1.0f, 0.0f);
    glColor3f(0, 0, 1); glVertex2f(0.0f, 0.6f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(96, 72, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -3.0, 3.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadIdentity();
    glTranslatef(-3.5f, 1.2f, 0.0f); glRotatef(30.0f, 0.0f, 0.0f, 1.0f); glScalef(1.5f, 2.0f, 1.0f);
    tri();
    glLoadIdentity();
    glScalef(1.5f, 2.0f, 1.0f); glRotatef(30.0f, 0.0f, 0.0f, 1.0f); glTranslatef(-0.6f, -1.4f, 0.0f);
    tri();
    glLoadIdentity();
    glTranslatef(1.0f, 1.0f, 0.0f); glRotatef(-125.0f, 0.0f, 0.0f, 2.0f); glScalef(-1.2f, 1.7f, 1.0f);
    tri();
    glLoadIdentity();
    glTranslatef(2.0f, -1.5f, 0.0f); glRotatef(70.0f, 1.0f, 1.0f, 1.0f); glScalef(2.0f, 2.0f, 2.0f);
    tri();
    glLoadIdentity();
    glTranslatef(-2.0f, -2.2f, 0.0f); glRotatef(60.0f, 1.0f, 0.0f, 0.0f); glScalef(3.0f, 2.5f, 1.0f);
    tri();
    glLoadIdentity();
    glTranslatef(3.2f, 2.5f, 0.0f); glRotatef(400.0f, 0.0f, 0.0f, -1.0f); glScalef(0.8f, -0.8f, 1.0f);
    tri();
    return scene_end(argc, argv);
}
