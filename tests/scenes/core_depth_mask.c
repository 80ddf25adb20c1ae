/* glDepthMask(GL_FALSE): fragments are still depth tested but do not write
 * depth, and glClear(GL_DEPTH_BUFFER_BIT) leaves the depth buffer alone. A
 * near grey quad is drawn with writes on; with writes off, a depth clear is
 * issued (and must not take effect) and a nearer red quad is drawn; a blue
 * quad between them in depth then passes over the red one but not over the
 * grey one. Writes are switched back on for a final green bar. */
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
    scene_begin(57, 39, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    glColor3f(0.5f, 0.5f, 0.5f);
    quad(4.0f, 4.0f, 30.0f, 34.0f, 0.5f);       /* depth 0.25, written */
    glDepthMask(GL_FALSE);
    glClear(GL_DEPTH_BUFFER_BIT);               /* no effect */
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(22.0f, 10.0f, 50.0f, 28.0f, 0.9f);     /* depth 0.05, not written */
    glColor3f(0.0f, 0.3f, 1.0f);
    quad(14.0f, 14.0f, 54.0f, 24.0f, 0.2f);     /* depth 0.4 */
    glDepthMask(GL_TRUE);
    glColor3f(0.0f, 1.0f, 0.2f);
    quad(10.0f, 20.0f, 46.0f, 36.0f, 0.0f);     /* depth 0.5, writes */
    glColor3f(1.0f, 1.0f, 0.0f);
    quad(2.0f, 2.0f, 55.0f, 8.0f, 0.1f);        /* depth 0.45 */
    return scene_end(argc, argv);
}
