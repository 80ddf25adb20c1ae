/* glLineStipple with GL_LINE_STIPPLE: patterns and repeat factors on lines in every
 * direction, strips (the pattern runs on across segments) against independent lines
 * (it starts again at each), a loop, wide stippled lines, a perspective clipped line,
 * and smooth colours along a dashed line. (Stippled polygon outlines are in
 * line_stipple_polygon.) */
#include "scene.h"
#include <math.h>

int main(int argc, char **argv)
{
    static const GLushort patterns[4] = {0x0F0F, 0xAAAA, 0x00FF, 0x1C47};
    int i;
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    /* A fan of lines per pattern and factor. */
    for (i = 0; i < 4; i++) {
        int k;
        glLineStipple(i + 1, patterns[i]);
        glColor3f(1.0f, 0.5f + 0.15f * (float)i, 0.2f);
        glBegin(GL_LINES);
        for (k = 0; k < 8; k++) {
            float a = 0.3927f * (float)k;
            glVertex2f(16.0f + 32.0f * (float)i, 16.0f);
            glVertex2f(16.0f + 32.0f * (float)i + 14.5f * cosf(a), 16.0f + 14.5f * sinf(a));
        }
        glEnd();
    }
    /* A strip and the same path as independent lines. */
    glLineStipple(2, 0x3F07);
    glColor3f(0.3f, 1.0f, 0.3f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 8; i++)
        glVertex2f(4.0f + 7.0f * (float)i, 36.0f + (i & 1 ? 8.0f : 0.0f));
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glVertex2f(68.0f + 7.0f * (float)i, 36.0f + (i & 1 ? 8.0f : 0.0f));
        glVertex2f(68.0f + 7.0f * (float)(i + 1), 36.0f + ((i + 1) & 1 ? 8.0f : 0.0f));
    }
    glEnd();
    /* A loop with smooth colours, and a wide stippled line. */
    glLineStipple(1, 0xF0F0);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(6, 52);
    glColor3f(0, 1, 0); glVertex2f(40, 56);
    glColor3f(0, 0, 1); glVertex2f(30, 70);
    glEnd();
    glLineWidth(3.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(46, 54); glVertex2f(90, 66.5f);
    glEnd();
    glLineWidth(1.0f);
    /* A clipped line in perspective. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(0, 72, 96, 24);
    glLineStipple(3, 0x6F6F);
    glColor3f(1.0f, 0.3f, 1.0f);
    glBegin(GL_LINES);
    glVertex3f(-3.0f, -0.5f, -2.0f); glVertex3f(2.0f, 0.6f, -6.0f);
    glEnd();
    return scene_end(argc, argv);
}
