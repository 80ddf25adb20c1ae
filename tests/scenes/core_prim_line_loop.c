/* GL_LINE_LOOP with distinct per-vertex colours, smooth on the left and flat
 * on the right. With flat shading each segment takes the colour of its later
 * vertex, and the closing segment (last vertex back to the first) takes the
 * colour of the FIRST vertex. A two-vertex loop draws the segment twice. */
#include "scene.h"

static const GLfloat pal[6][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}
};

static void loop(GLfloat x0)
{
    int i;
    static const GLfloat p[6][2] = {
        {4.5f, 3.5f}, {26.5f, 5.5f}, {29.5f, 24.5f},
        {17.5f, 36.5f}, {3.5f, 30.5f}, {9.5f, 14.25f}
    };
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 6; i++) {
        glColor3fv(pal[i]);
        glVertex2f(p[i][0] + x0, p[i][1]);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1); glVertex2f(x0 + 8.5f, 40.5f);
    glColor3f(1, 0.5f, 0); glVertex2f(x0 + 26.5f, 42.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(66, 45, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    loop(0.0f);
    glShadeModel(GL_FLAT);
    loop(33.0f);
    return scene_end(argc, argv);
}
