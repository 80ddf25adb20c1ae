/* Clipping under glOrtho: smooth coloured triangles cross each of the six
 * clip planes. Four stick out of the left, right, bottom and top of the
 * window; two lie inside in x and y but slope in z through the near plane
 * (z = 1 maps to window depth 0) and the far plane, so they are cut along a
 * line and the new vertices get interpolated colours. A seventh triangle is
 * entirely beyond the far plane and must vanish. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(71, 53, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.5, 1.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_TRIANGLES);
    /* left */
    glColor3f(1, 0, 0); glVertex2f(-2.6f, 0.1f);
    glColor3f(0, 1, 0); glVertex2f(-1.4f, 0.9f);
    glColor3f(0, 0, 1); glVertex2f(-1.6f, -0.7f);
    /* right */
    glColor3f(1, 1, 0); glVertex2f(2.9f, -0.4f);
    glColor3f(0, 1, 1); glVertex2f(1.3f, 0.2f);
    glColor3f(1, 0, 1); glVertex2f(1.7f, -1.2f);
    /* bottom */
    glColor3f(1, 0.5f, 0); glVertex2f(-0.9f, -1.2f);
    glColor3f(0, 0.5f, 1); glVertex2f(0.2f, -2.4f);
    glColor3f(1, 1, 1); glVertex2f(0.8f, -0.9f);
    /* top */
    glColor3f(1, 1, 1); glVertex2f(-0.7f, 1.1f);
    glColor3f(1, 0, 0); glVertex2f(0.9f, 1.3f);
    glColor3f(0, 0, 1); glVertex2f(0.1f, 2.2f);
    /* near: z from 0 to 3 */
    glColor3f(1, 0, 0); glVertex3f(-1.2f, -0.6f, 0.0f);
    glColor3f(0, 1, 0); glVertex3f(-0.2f, -0.4f, 3.0f);
    glColor3f(0, 0, 1); glVertex3f(-0.9f, 0.8f, 1.5f);
    /* far: z from 0.5 down to -2.5 */
    glColor3f(1, 1, 0); glVertex3f(0.1f, -0.5f, 0.5f);
    glColor3f(0, 1, 1); glVertex3f(1.1f, 0.5f, -2.5f);
    glColor3f(1, 0, 1); glVertex3f(0.0f, 0.9f, -1.2f);
    /* fully beyond the far plane */
    glColor3f(1, 1, 1); glVertex3f(-1.9f, -1.4f, -1.1f);
    glColor3f(1, 1, 1); glVertex3f(1.9f, -1.4f, -1.2f);
    glColor3f(1, 1, 1); glVertex3f(0.0f, 1.4f, -5.0f);
    glEnd();
    return scene_end(argc, argv);
}
