/* GL_LINE and GL_POINT polygon modes with smooth and flat colour. Columns:
 * two GL_QUADS, a GL_POLYGON hexagon, a GL_TRIANGLE_FAN of four triangles
 * and a GL_QUAD_STRIP of three quads, every vertex a different colour.
 * Rows, bottom to top: GL_LINE smooth (colours interpolate along each
 * edge); GL_LINE flat (every edge of a primitive takes the primitive's
 * provoking colour: the 4th vertex of a quad, the 1st of a polygon, the
 * last of each fan triangle or strip quad); GL_POINT smooth (each point
 * its own vertex colour); GL_POINT flat (all points of a primitive in its
 * provoking colour). GL_FRONT_AND_BACK, points of size 4, lines of width 2. */
#include "scene.h"
#include <math.h>

static void color(int i)
{
    static const GLfloat pal[8][3] = {
        {1, 0.12f, 0.12f}, {0.12f, 1, 0.12f}, {0.2f, 0.35f, 1}, {1, 1, 0.12f},
        {0.12f, 1, 1}, {1, 0.2f, 1}, {1, 0.6f, 0.2f}, {0.92f, 0.92f, 0.92f}
    };
    glColor3fv(pal[i % 8]);
}

static void shapes(GLfloat y)
{
    int i;
    glBegin(GL_QUADS);
    for (i = 0; i < 8; i++) {
        color(i);
        glVertex2f(3.0f + (GLfloat)((i / 4) * 16 + ((i % 4 == 1 || i % 4 == 2) ? 12 : 0)),
                   y + 3.0f + (GLfloat)(i % 4 >= 2 ? 22 - i / 4 * 4 : i / 4 * 3));
    }
    glEnd();
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        color(i + 2);
        glVertex2f(48.0f + 13.0f * (GLfloat)cos(1.047 * i + 0.2),
                   y + 14.0f + 11.0f * (GLfloat)sin(1.047 * i + 0.2));
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < 6; i++) {
        color(i + 4);
        if (i == 0)
            glVertex2f(67.0f, y + 3.0f);
        else
            glVertex2f(67.0f + 24.0f * (GLfloat)cos(0.37 * (i - 1)),
                       y + 3.0f + 22.0f * (GLfloat)sin(0.37 * (i - 1)));
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 8; i++) {
        color(7 - i);
        glVertex2f(98.0f + 9.0f * (GLfloat)(i / 2),
                   y + ((i & 1) ? 3.0f + (GLfloat)(i / 2) : 25.0f - (GLfloat)(i / 2)));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int r;
    scene_begin(128, 112, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(4.0f);
    glLineWidth(2.0f);
    for (r = 0; r < 4; r++) {
        glPolygonMode(GL_FRONT_AND_BACK, r < 2 ? GL_LINE : GL_POINT);
        glShadeModel(r & 1 ? GL_FLAT : GL_SMOOTH);
        shapes(28.0f * (GLfloat)r);
    }
    return scene_end(argc, argv);
}
