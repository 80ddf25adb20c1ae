/* Smooth-coloured lines: colour ramps along single segments in every octant,
 * short lines of length 0 to 3 pixels with endpoints at pixel centres, pixel
 * corners and quarter positions (which pixels the line's first and last
 * fragments land on), a smooth GL_LINE_STRIP spiral and a smooth
 * GL_LINE_LOOP of width 2. */
#include "scene.h"

int main(int argc, char **argv)
{
    int i;
    scene_begin(99, 67, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        static const GLfloat d[8][2] = {
            {20, 3}, {3, 20}, {-3, 20}, {-20, 3}, {-20, -3}, {-3, -20}, {3, -20}, {20, -3}
        };
        glColor3f(1, 0, 0); glVertex2f(22.4f, 22.3f);
        glColor3f(0, (GLfloat)(i & 1), 1); glVertex2f(22.4f + d[i][0], 22.3f + d[i][1]);
    }
    glEnd();

    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        GLfloat x = 48.0f + 3.0f * (GLfloat)(i % 8), y = 3.0f + 5.0f * (GLfloat)(i / 8);
        GLfloat off = (GLfloat)(i % 4) * 0.25f, len = (GLfloat)(i % 5) * 0.75f;
        glColor3f(1, 1, 0); glVertex2f(x + off, y + off);
        glColor3f(0, 1, 1); glVertex2f(x + off + (i & 8 ? 0.0f : len), y + off + (i & 8 ? len : 0.0f));
    }
    glEnd();

    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 40; i++) {
        GLfloat r = 2.0f + 0.5f * (GLfloat)i, s = (GLfloat)i / 39.0f;
        int q = i % 4;
        glColor3f(1.0f - s, s, 0.5f);
        glVertex2f(74.5f + (q == 0 ? r : q == 2 ? -r : 0.0f) + 0.3f,
                   40.5f + (q == 1 ? r : q == 3 ? -r : 0.0f) + 0.1f);
    }
    glEnd();

    glLineWidth(2.0f);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 1); glVertex2f(5.0f, 48.0f);
    glColor3f(0, 1, 0); glVertex2f(45.0f, 50.0f);
    glColor3f(1, 1, 1); glVertex2f(38.0f, 64.0f);
    glColor3f(0, 0, 1); glVertex2f(9.0f, 62.0f);
    glEnd();
    return scene_end(argc, argv);
}
