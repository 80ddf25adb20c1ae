/* Culling of strips, fans and polygons: every triangle of a
 * GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN or GL_QUAD_STRIP has the winding of
 * its first triangle (the strip order is alternated internally), and a
 * GL_POLYGON has one winding. Columns: triangle strip, triangle fan, quad
 * strip, polygon; each cell holds the shape drawn counter-clockwise (left)
 * and mirrored, so clockwise (right), with smooth per-vertex colours and
 * lighting off. Rows, bottom to top: no culling; GL_BACK with GL_CCW;
 * GL_BACK with glFrontFace(GL_CW); GL_FRONT with GL_CCW. */
#include "scene.h"

static const GLfloat strip[6][2] = {{0, 9}, {1, 0}, {5, 10}, {7, 1}, {10, 9}, {13, 0}};
static const GLfloat fan[6][2] = {{1, 1}, {13, 2}, {12, 7}, {8, 11}, {3, 10}, {0, 6}};
static const GLfloat poly[5][2] = {{2, 0}, {12, 1}, {13, 8}, {6, 11}, {0, 6}};

static void shape(int kind, GLfloat x, GLfloat y, GLfloat sx)
{
    static const GLenum prim[4] = {GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP, GL_POLYGON};
    const GLfloat (*v)[2] = kind == 1 ? fan : kind == 3 ? poly : strip;
    int i, n = kind == 3 ? 5 : 6;
    glBegin(prim[kind]);
    for (i = 0; i < n; i++) {
        GLfloat vx = v[i][0], vy = v[i][1];
        if (kind == 2) { /* quad strip: pairs of (top, bottom) */
            vx = (GLfloat)(i / 2) * 6.0f + (GLfloat)(i & 1);
            vy = (i & 1) ? 0.0f : 10.0f + (GLfloat)(i / 2);
        }
        glColor3f(i % 3 == 0 ? 1.0f : 0.2f, i % 3 == 1 ? 1.0f : 0.2f, i % 3 == 2 ? 1.0f : 0.35f);
        glVertex2f(x + sx * vx, y + vy);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int r, c;
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (r = 0; r < 4; r++) {
        if (r == 0)
            glDisable(GL_CULL_FACE);
        else
            glEnable(GL_CULL_FACE);
        glCullFace(r == 3 ? GL_FRONT : GL_BACK);
        glFrontFace(r == 2 ? GL_CW : GL_CCW);
        for (c = 0; c < 4; c++) {
            GLfloat x = 32.0f * (GLfloat)c, y = 24.0f * (GLfloat)r + 6.0f;
            shape(c, x + 1.5f, y, 1.0f);
            shape(c, x + 30.5f, y, -1.0f);
        }
    }
    return scene_end(argc, argv);
}
