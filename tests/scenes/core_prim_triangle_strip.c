/* GL_TRIANGLE_STRIP of eight vertices (six triangles) with distinct colours,
 * smooth in the lower half and flat in the upper half. With flat shading
 * triangle i takes the colour of vertex i+2, so every strip triangle shows a
 * different colour; the strip alternates winding, and a two-vertex strip must
 * draw nothing. */
#include "scene.h"

static const GLfloat pal[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}
};

static void strip(GLfloat y0)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        GLfloat x = 3.0f + 9.5f * (GLfloat)i;
        GLfloat y = (i & 1) ? y0 + 25.0f - (GLfloat)i : y0 + 3.0f + (GLfloat)i * 0.5f;
        glColor3fv(pal[i]);
        glVertex2f(x, y);
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    glVertex2f(1.0f, y0 + 1.0f);
    glVertex2f(70.0f, y0 + 1.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(75, 58, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    strip(0.0f);
    glShadeModel(GL_FLAT);
    strip(29.0f);
    return scene_end(argc, argv);
}
