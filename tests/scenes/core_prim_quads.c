/* GL_QUADS with distinct per-vertex colours, smooth on the left and flat on
 * the right (each quad takes the colour of its fourth vertex). Includes an
 * axis-aligned quad, a rotated one and a trapezoid, plus three trailing
 * vertices that do not make a quad and must be ignored. Smooth quads are
 * drawn as two triangles, so the choice of diagonal shows in the colours
 * (Mesa splits along v0-v2). */
#include "scene.h"

static const GLfloat pal[12][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0},
    {0.5f, 0, 1}, {0, 0.5f, 0.5f}, {1, 0, 0.5f}, {0.5f, 1, 0}
};
static const GLfloat v[15][2] = {
    {2, 2}, {14, 2}, {14, 14}, {2, 14},
    {24, 3}, {31, 12}, {21.5f, 19.25f}, {15.5f, 10},
    {3, 20}, {30, 22}, {25, 35}, {8, 33},
    {0, 36}, {33, 36}, {33, 40}
};

static void quads(GLfloat x0)
{
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 15; i++) {
        glColor3fv(pal[i % 12]);
        glVertex2f(x0 + v[i][0], v[i][1]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(66, 40, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    quads(0.0f);
    glShadeModel(GL_FLAT);
    quads(33.0f);
    return scene_end(argc, argv);
}
