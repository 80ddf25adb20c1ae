/* GL_QUAD_STRIP of ten vertices (four quads) with distinct colours, smooth in
 * the lower half and flat in the upper half. With flat shading quad i takes
 * the colour of vertex 2i+3 (the last vertex of the quad). A trailing odd
 * vertex must be ignored. The diagonal each smooth quad is split along shows
 * in the colours. */
#include "scene.h"

static const GLfloat pal[11][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1},
    {1, 1, 1}, {1, 0.5f, 0}, {0.5f, 0, 1}, {0, 0.5f, 0.5f}, {1, 1, 1}
};

static void strip(GLfloat y0)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 5; i++) {
        GLfloat x = 2.0f + 16.0f * (GLfloat)i;
        GLfloat lift = (GLfloat)(i * i) * 0.75f;
        glColor3fv(pal[2 * i]);
        glVertex2f(x, y0 + 2.0f + lift);
        glColor3fv(pal[2 * i + 1]);
        glVertex2f(x + ((i & 1) ? 3.0f : -1.0f), y0 + 24.0f - lift * 0.5f);
    }
    glColor3fv(pal[10]);
    glVertex2f(90.0f, y0);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(71, 53, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    strip(0.0f);
    glShadeModel(GL_FLAT);
    strip(26.0f);
    return scene_end(argc, argv);
}
