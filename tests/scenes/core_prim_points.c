/* GL_POINTS with distinct per-vertex colours, drawn once with smooth and once
 * with flat shading (flat must not change a point's colour: each point is its
 * own provoking vertex). Points of size 1 and 3 sit at pixel centres and at
 * quarter-pixel offsets from them, on an odd 37x23 window. */
#include "scene.h"

static const GLfloat pal[7][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 1}
};

static void row(GLfloat y, GLfloat off)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < 7; i++) {
        glColor3fv(pal[i]);
        glVertex2f(3.5f + 5.0f * (GLfloat)i + off, y + off);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(37, 23, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glShadeModel(GL_SMOOTH);
    row(2.5f, 0.0f);
    row(5.5f, 0.25f);
    glPointSize(3.0f);
    row(9.5f, 0.0f);

    glShadeModel(GL_FLAT);
    glPointSize(1.0f);
    row(13.5f, 0.0f);
    row(16.5f, -0.25f);
    glPointSize(3.0f);
    row(20.0f, 0.0f);
    return scene_end(argc, argv);
}
