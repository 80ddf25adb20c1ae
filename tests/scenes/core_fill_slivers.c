/* Thin slivers: long triangles less than a pixel wide at many slopes, a fan of
 * needles with very small angles meeting at one point, and degenerate
 * (zero-area) triangles that must draw nothing. Only pixels whose centres
 * fall strictly inside (or on an owned edge) may be lit, so the slivers break
 * up into dotted runs whose exact pattern is checked. */
#include "scene.h"

int main(int argc, char **argv)
{
    int i;
    scene_begin(97, 61, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    /* horizontal-ish slivers of widths 0.1 .. 0.9 */
    for (i = 0; i < 9; i++) {
        GLfloat y = 2.0f + 3.0f * (GLfloat)i, wdt = 0.1f * (GLfloat)(i + 1);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0, 0); glVertex2f(1.0f, y);
        glColor3f(1, 1, 0); glVertex2f(60.0f, y + 1.3f);
        glColor3f(1, 1, 1); glVertex2f(60.0f, y + 1.3f + wdt);
        glEnd();
    }
    /* steep slivers */
    for (i = 0; i < 6; i++) {
        GLfloat x = 3.0f + 5.0f * (GLfloat)i;
        glBegin(GL_TRIANGLES);
        glColor3f(0, 1, 0); glVertex2f(x, 30.0f);
        glColor3f(0, 1, 1); glVertex2f(x + 2.0f + 0.1f * (GLfloat)i, 59.0f);
        glColor3f(0, 0, 1); glVertex2f(x + 2.2f + 0.15f * (GLfloat)i, 59.0f);
        glEnd();
    }
    /* needle fan */
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(65.3f, 31.1f);
    for (i = 0; i <= 24; i++) {
        GLfloat a = (GLfloat)i * 1.3f;
        glColor3f((GLfloat)(i & 1), 0.5f, (GLfloat)((i >> 1) & 1));
        glVertex2f(95.0f - a * 0.2f, 33.0f + a);
    }
    glEnd();
    /* degenerate: collinear and repeated vertices */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 1);
    glVertex2f(62.0f, 2.0f); glVertex2f(94.0f, 26.0f); glVertex2f(78.0f, 14.0f);
    glVertex2f(70.5f, 20.5f); glVertex2f(70.5f, 20.5f); glVertex2f(90.5f, 4.5f);
    glVertex2f(66.0f, 26.0f); glVertex2f(66.0f, 26.0f); glVertex2f(66.0f, 26.0f);
    glEnd();
    return scene_end(argc, argv);
}
