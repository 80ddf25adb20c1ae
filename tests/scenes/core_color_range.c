/* Colours outside [0, 1]: glColor3f(2, -1, 0.5) and friends on smooth shaded
 * triangles. Fixed-function GL clamps each vertex colour to [0, 1] before
 * interpolation, so a vertex at red 2 interpolates from 1, not from 2 (the
 * ramp does not saturate early). Alpha out of range is clamped the same way
 * (glColor4f/glColor4d), and a flat triangle has an out-of-range provoking
 * colour. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(67, 45, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(2.0f, -1.0f, 0.5f);        glVertex2f(1.0f, 1.0f);
    glColor3f(0.0f, 1.0f, 0.0f);         glVertex2f(40.0f, 3.0f);
    glColor3f(-0.5f, 0.25f, 3.0f);       glVertex2f(8.0f, 43.0f);

    glColor4f(1.5f, 0.2f, -2.0f, 4.0f);  glVertex2f(66.0f, 44.0f);
    glColor4f(-1.0f, 2.0f, 0.8f, -1.0f); glVertex2f(30.0f, 44.0f);
    glColor4d(0.1, -0.3, 1.7, 0.5);      glVertex2f(60.0f, 14.0f);
    glEnd();

    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 0.0f, 0.0f);         glVertex2f(44.0f, 1.0f);
    glColor3f(0.0f, 0.0f, 0.0f);         glVertex2f(66.0f, 1.0f);
    glColor3d(-3.0, 1.25, 100.0);        glVertex2f(56.0f, 11.0f);
    glEnd();
    return scene_end(argc, argv);
}
