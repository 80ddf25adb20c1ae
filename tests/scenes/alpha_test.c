/* The alpha test (glAlphaFunc with GL_ALPHA_TEST): every comparison against a reference
 * of 0.5 on smooth quads whose alpha runs from 0 to 1 (so the cut falls inside them),
 * flat quads and lines and points with alpha exactly at, below and above the reference,
 * the test before the depth test (rejected fragments write no depth), and bitmaps and
 * glDrawPixels images tested by their alpha. */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const GLubyte glyph[8] = {0xFF, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF};
    static GLubyte img[8 * 8 * 4];
    int i;
    for (i = 0; i < 64; i++) {
        img[i * 4 + 0] = 255;
        img[i * 4 + 1] = (GLubyte)(i * 4);
        img[i * 4 + 2] = 64;
        img[i * 4 + 3] = (GLubyte)(i * 4);
    }
    scene_begin(96, 72, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    for (i = 0; i < 8; i++) {
        float x = 12.0f * (float)i;
        glAlphaFunc(funcs[i], 0.5f);
        glShadeModel(GL_SMOOTH);
        glBegin(GL_QUADS);
        glColor4f(1.0f, 0.3f, 0.2f, 0.0f); glVertex2f(x + 1, 2);
        glColor4f(1.0f, 0.8f, 0.2f, 0.0f); glVertex2f(x + 11, 2);
        glColor4f(0.2f, 0.8f, 1.0f, 1.0f); glVertex2f(x + 11, 30);
        glColor4f(0.2f, 0.3f, 1.0f, 1.0f); glVertex2f(x + 1, 30);
        glEnd();
        /* flat alpha 0.5 exactly, just below and just above */
        glColor4f(0.9f, 0.9f, 0.9f, 0.5f);
        glRectf(x + 1, 32, x + 4, 40);
        glColor4f(0.9f, 0.5f, 0.9f, 0.49999997f);
        glRectf(x + 4, 32, x + 7, 40);
        glColor4f(0.5f, 0.9f, 0.9f, 0.50000006f);
        glRectf(x + 7, 32, x + 11, 40);
        glBegin(GL_LINES);
        glColor4f(1, 1, 0, 0.25f); glVertex2f(x + 1, 42.5f); glColor4f(1, 1, 0, 0.75f); glVertex2f(x + 11, 42.5f);
        glEnd();
        glBegin(GL_POINTS);
        glColor4f(0, 1, 0, 0.75f); glVertex2f(x + 3.5f, 45.5f);
        glColor4f(0, 1, 0, 0.25f); glVertex2f(x + 8.5f, 45.5f);
        glEnd();
    }
    /* Rejected fragments write no depth: a quad with alpha 0 in front leaves the
     * quad behind it visible. */
    glAlphaFunc(GL_GREATER, 0.1f);
    glEnable(GL_DEPTH_TEST);
    glColor4f(1, 1, 1, 0.0f);
    glBegin(GL_QUADS);
    glVertex3f(2, 48, 0.5f); glVertex3f(30, 48, 0.5f); glVertex3f(30, 70, 0.5f); glVertex3f(2, 70, 0.5f);
    glEnd();
    glColor4f(0.3f, 1.0f, 0.3f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(6, 52, 0); glVertex3f(26, 52, 0); glVertex3f(26, 66, 0); glVertex3f(6, 66, 0);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    /* Bitmaps and images by alpha. */
    glAlphaFunc(GL_GEQUAL, 0.5f);
    glColor4f(1.0f, 0.5f, 0.0f, 0.6f);
    glRasterPos2i(36, 52);
    glBitmap(8, 8, 0, 0, 10, 0, glyph);
    glColor4f(0.0f, 0.5f, 1.0f, 0.4f);
    glRasterPos2i(48, 52);
    glBitmap(8, 8, 0, 0, 10, 0, glyph);
    glRasterPos2i(64, 50);
    glPixelZoom(2.0f, 2.0f);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    return scene_end(argc, argv);
}
