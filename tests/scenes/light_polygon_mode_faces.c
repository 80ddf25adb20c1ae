/* glPolygonMode set separately for front and back faces. Columns: a quad
 * drawn counter-clockwise, the same quad clockwise, a pentagon (GL_POLYGON)
 * CCW, the pentagon CW, a CCW GL_TRIANGLE_STRIP of four triangles and a CW
 * GL_QUAD_STRIP of two quads. Rows, bottom to top: front GL_LINE / back
 * GL_FILL; front GL_POINT / back GL_LINE; GL_FRONT_AND_BACK GL_LINE; front
 * GL_FILL / back GL_POINT. Only real polygon edges are drawn in GL_LINE
 * mode: no diagonal inside a quad, pentagon or quad-strip quad, but every
 * triangle edge of the triangle strip. Smooth per-vertex colours, points
 * of size 3, lines of width 1, no culling, lighting off. */
#include "scene.h"

static const GLfloat quad[4][2] = {{2, 3}, {20, 2}, {21, 20}, {3, 19}};
static const GLfloat pent[5][2] = {{4, 2}, {19, 3}, {21, 14}, {11, 21}, {2, 13}};
static const GLfloat strip[6][2] = {{2, 20}, {3, 3}, {9, 21}, {11, 2}, {19, 19}, {21, 4}};

static void color(int i)
{
    glColor3f(i % 3 == 0 ? 1.0f : 0.15f, i % 3 == 1 ? 1.0f : 0.15f, i % 3 == 2 ? 1.0f : 0.25f);
}

static void shape(int col, GLfloat x, GLfloat y)
{
    int i, cw = col & 1, n = col < 2 ? 4 : col < 4 ? 5 : 6;
    glBegin(col < 2 ? GL_QUADS : col < 4 ? GL_POLYGON : cw ? GL_QUAD_STRIP : GL_TRIANGLE_STRIP);
    for (i = 0; i < n; i++) {
        int k = cw && col < 4 ? n - 1 - i : i;
        const GLfloat *v = col < 2 ? quad[k] : col < 4 ? pent[k] : strip[k];
        color(i);
        /* the quad strip is the triangle strip mirrored in y: clockwise */
        glVertex2f(x + v[0], y + (col == 5 ? 23.0f - v[1] : v[1]));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum front[4] = {GL_LINE, GL_POINT, GL_LINE, GL_FILL};
    static const GLenum back[4] = {GL_FILL, GL_LINE, GL_LINE, GL_POINT};
    int r, c;
    scene_begin(144, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(3.0f);
    for (r = 0; r < 4; r++) {
        glPolygonMode(GL_FRONT, front[r]);
        glPolygonMode(GL_BACK, back[r]);
        if (r == 2)
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        for (c = 0; c < 6; c++)
            shape(c, 24.0f * (GLfloat)c + 0.5f, 24.0f * (GLfloat)r + 0.5f);
    }
    return scene_end(argc, argv);
}
