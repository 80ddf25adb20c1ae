/* glColorMask on some channels, for clears and for drawing. The window is
 * cleared to white, then with only red and alpha writable cleared to
 * (0, x, x, 0.25); then smooth triangles are drawn with green masked, with
 * only blue writable, with all channels masked (nothing changes), and with
 * everything writable again. Alpha is part of the output image. */
#include "scene.h"

static void tri(GLfloat x0, GLfloat y0)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.0f, 0.2f, 0.9f); glVertex2f(x0, y0);
    glColor4f(0.1f, 0.9f, 0.0f, 0.4f); glVertex2f(x0 + 30.0f, y0 + 4.0f);
    glColor4f(0.3f, 0.6f, 1.0f, 0.7f); glVertex2f(x0 + 10.0f, y0 + 24.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(67, 53, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.0f, 0.5f, 0.5f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);

    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    tri(1.0f, 1.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    tri(34.0f, 1.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    tri(1.0f, 27.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    tri(34.0f, 27.0f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    tri(20.0f, 14.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    return scene_end(argc, argv);
}
