/* primitives.c: the ten glBegin modes side by side, each with the same six vertices on a
 * circle and a colour per vertex: points, lines, line strip, line loop, triangles,
 * triangle strip, triangle fan, quads, quad strip, polygon. The top row is smooth shaded,
 * the bottom row flat shaded (each primitive takes its provoking vertex's colour). */
#include <math.h>

#include "example.h"

static const GLenum modes[10] = {
    GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON,
};

static void shape(GLenum mode)
{
    int i;
    glBegin(mode);
    for (i = 0; i < 6; i++) {
        double a = i * 3.14159265358979 / 3.0;
        glColor3f(i % 3 == 0, i % 3 == 1, i % 3 == 2 || i == 3);
        /* Strips want their vertices zig-zagging; the others go round the circle. */
        if (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP)
            a = (i / 2) * 3.14159265358979 / 2.0 + (i % 2) * 3.14159265358979;
        glVertex2d(28.0 * cos(a), 28.0 * sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    int m, row;
    example_begin(640, 140);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 640.0, 0.0, 140.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glPointSize(4.0f);
    glLineWidth(2.0f);
    for (row = 0; row < 2; row++) {
        glShadeModel(row == 0 ? GL_SMOOTH : GL_FLAT);
        for (m = 0; m < 10; m++) {
            glLoadIdentity();
            glTranslatef(32.0f + 64.0f * m, row == 0 ? 104.0f : 36.0f, 0.0f);
            shape(modes[m]);
        }
    }
    return example_end(argc, argv, "primitives");
}
