/* Modelview transforms in double precision: glTranslated, glRotated about the
 * z axis, about an oblique axis (which is normalised) and about x, glScaled
 * with non-uniform and negative factors, composed in different orders on the
 * same smooth coloured triangle so that order matters. The projection is a
 * centred glOrtho on a 96x72 window. */
#include "scene.h"

static void tri(void)
{
    glBegin(GL_TRIANGLES);
    glColor3d(1.0, 0.0, 0.0); glVertex2d(0.0, 0.0);
    glColor3d(0.0, 1.0, 0.0); glVertex2d(1.0, 0.0);
    glColor3d(0.0, 0.0, 1.0); glVertex2d(0.0, 0.6);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(96, 72, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -3.0, 3.0, -5.0, 5.0); /* same image as core_xform_rts_f */
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);

    glLoadIdentity();
    glTranslated(-3.5, 1.2, 0.0); glRotated(30.0, 0.0, 0.0, 1.0); glScaled(1.5, 2.0, 1.0);
    tri();
    glLoadIdentity();
    glScaled(1.5, 2.0, 1.0); glRotated(30.0, 0.0, 0.0, 1.0); glTranslated(-0.6, -1.4, 0.0);
    tri();
    glLoadIdentity();
    glTranslated(1.0, 1.0, 0.0); glRotated(-125.0, 0.0, 0.0, 2.0); glScaled(-1.2, 1.7, 1.0);
    tri();
    glLoadIdentity();
    glTranslated(2.0, -1.5, 0.0); glRotated(70.0, 1.0, 1.0, 1.0); glScaled(2.0, 2.0, 2.0);
    tri();
    glLoadIdentity();
    glTranslated(-2.0, -2.2, 0.0); glRotated(60.0, 1.0, 0.0, 0.0); glScaled(3.0, 2.5, 1.0);
    tri();
    glLoadIdentity();
    glTranslated(3.2, 2.5, 0.0); glRotated(400.0, 0.0, 0.0, -1.0); glScaled(0.8, -0.8, 1.0);
    tri();
    return scene_end(argc, argv);
}
