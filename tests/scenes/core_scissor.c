/* glScissor with GL_SCISSOR_TEST on glClear and on drawing: scissored clears
 * of colour and of depth (the depth-cleared box lets a far quad through),
 * boxes that hang over the window edge, a zero-width box that blocks
 * everything, drawing of a large smooth triangle and a wide line through a
 * box, and a box set while the test is disabled (no effect until enabled). */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(77, 51, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glEnable(GL_SCISSOR_TEST);
    glScissor(3, 30, 20, 15);
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(60, 38, 40, 40);                 /* over the top-right corner */
    glClearColor(0.0f, 0.6f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(-5, -5, 12, 20);                 /* over the bottom-left corner */
    glClearColor(0.7f, 0.7f, 0.7f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glScissor(10, 5, 40, 30);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);                     /* far, passes only where cleared to 1 */
    glColor3f(1, 0, 0); glVertex3f(-10.0f, -10.0f, -0.5f);
    glColor3f(0, 1, 0); glVertex3f(90.0f, 10.0f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(30.0f, 60.0f, -0.5f);
    glEnd();

    glDisable(GL_DEPTH_TEST);
    glScissor(30, 0, 0, 51);                   /* zero width: nothing */
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glVertex2f(0.0f, 0.0f); glVertex2f(77.0f, 0.0f);
    glVertex2f(77.0f, 51.0f); glVertex2f(0.0f, 51.0f);
    glEnd();

    glScissor(55, 3, 12, 30);
    glLineWidth(5.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(40.0f, 5.0f);
    glColor3f(1, 0, 1); glVertex2f(76.0f, 40.0f);
    glEnd();

    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, 5, 5);                     /* test off: no effect */
    glColor3f(0, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(25.0f, 40.0f); glVertex2f(55.0f, 42.0f); glVertex2f(40.0f, 50.0f);
    glEnd();
    return scene_end(argc, argv);
}
