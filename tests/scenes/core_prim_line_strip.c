/* GL_LINE_STRIP with a distinct colour at every vertex, smooth in the upper
 * half and flat in the lower half (each segment takes the colour of its later
 * vertex). The zig-zag has segments of every slope class and shares vertices
 * between segments, so the join pixels show which segment wrote last; a
 * one-vertex strip must draw nothing. */
#include "scene.h"

static const GLfloat pal[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}
};
static const GLfloat pts[8][2] = {
    {2.5f, 2.5f}, {12.5f, 18.5f}, {20.5f, 3.5f}, {34.25f, 10.75f},
    {40.5f, 19.5f}, {47.5f, 2.5f}, {58.0f, 15.0f}, {65.5f, 4.5f}
};

static void strip(GLfloat y0)
{
    int i;
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(pal[i]);
        glVertex2f(pts[i][0], pts[i][1] + y0);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(30.5f, y0 + 20.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(69, 45, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    strip(23.0f);
    glShadeModel(GL_FLAT);
    strip(0.0f);
    return scene_end(argc, argv);
}
