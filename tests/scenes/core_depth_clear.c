/* glClearDepth(0.5): after the depth clear every fragment farther than 0.5
 * fails GL_LESS. Constant-depth bars at window depths 0.3, 0.5 and 0.7 show
 * which pass, and a triangle sloping in depth from 0.1 to 0.9 is cut along the
 * line where its depth crosses 0.5. A second clear with glClearDepth(2.0)
 * (clamped to 1.0) restricted by the scissor re-opens a strip on the right. */
#include "scene.h"

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(63, 47, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearDepth(2.0);
    glEnable(GL_SCISSOR_TEST);
    glScissor(48, 0, 15, 47);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);

    glColor3f(1.0f, 0.0f, 0.0f);
    quad(2.0f, 2.0f, 61.0f, 6.0f, 0.4f);        /* 0.3 */
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(2.0f, 8.0f, 61.0f, 12.0f, 0.0f);       /* 0.5 */
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(2.0f, 14.0f, 61.0f, 18.0f, -0.4f);     /* 0.7 */

    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);    glVertex3f(3.0f, 20.0f, 0.8f);
    glColor3f(1, 0, 1);    glVertex3f(60.0f, 24.0f, -0.8f);
    glColor3f(0, 1, 1);    glVertex3f(20.0f, 45.0f, 0.0f);
    glEnd();
    return scene_end(argc, argv);
}
