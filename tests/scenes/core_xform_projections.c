/* glOrtho and glFrustum with unusual parameters, each in its own viewport of
 * a 119x61 window: an off-centre ortho, a mirrored ortho (left > right and
 * bottom > top, which flips the picture), a wide symmetric frustum and an
 * off-axis frustum with near far from the eye. The same smooth
 * coloured object (three triangles at eye depths 2.5 to 4.5, the farthest
 * tilted in depth) is drawn in each; no depth test, so draw order shows. */
#include "scene.h"

static void object(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.0f, -1.0f, -4.5f);
    glColor3f(1, 1, 0); glVertex3f(1.2f, -0.8f, -2.8f);
    glColor3f(1, 0, 1); glVertex3f(0.0f, 1.3f, -4.0f);
    glColor3f(0, 1, 0); glVertex3f(-1.1f, 0.9f, -3.0f);
    glColor3f(0, 1, 1); glVertex3f(-0.2f, -0.3f, -3.0f);
    glColor3f(0, 0.5f, 0); glVertex3f(0.4f, 1.0f, -3.0f);
    glColor3f(0, 0, 1); glVertex3f(0.1f, -0.9f, -2.5f);
    glColor3f(0.5f, 0.5f, 1); glVertex3f(0.9f, -0.2f, -2.5f);
    glColor3f(1, 1, 1); glVertex3f(0.3f, 0.1f, -2.5f);
    glEnd();
}

static void view(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    object();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    scene_begin(119, 61, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 2.2, -1.5, 1.6, 2.0, 6.0);
    view(0, 0, 29, 29);
    glOrtho(1.5, -1.5, 1.4, -1.2, -3.0, 10.0);
    view(30, 0, 31, 29);
    glFrustum(-1.0, 1.0, -0.8, 0.8, 1.0, 8.0);
    view(62, 0, 57, 61);
    glFrustum(-0.5, 1.4, -0.9, 0.7, 2.0, 4.4);
    view(0, 30, 61, 31);
    return scene_end(argc, argv);
}
