/* Blending: every source and destination factor pair of glBlendFunc (a 15 x 14 grid of
 * cells, each a smooth-shaded quad with varying alpha over a striped background), the
 * five glBlendEquation equations, glBlendColor with the constant factors, and blending
 * with a colour mask. */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLenum src[15] = {
        GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
        GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
        GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
        GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA};
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                  GL_MIN, GL_MAX};
    int i, j;
    scene_begin(15 * 8, 14 * 8 + 16, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Background: stripes with varying colour and alpha. */
    glBegin(GL_QUADS);
    for (i = 0; i < 15 * 8; i += 2) {
        float t = (float)i / 120.0f;
        glColor4f(t, 1.0f - t, 0.5f, 0.25f + 0.7f * t);
        glVertex2f((float)i, 0.0f);
        glVertex2f((float)i + 2.0f, 0.0f);
        glColor4f(0.9f - 0.5f * t, 0.3f, t, 1.0f - 0.8f * t);
        glVertex2f((float)i + 2.0f, 128.0f);
        glVertex2f((float)i, 128.0f);
    }
    glEnd();
    glEnable(GL_BLEND);
    glBlendColor(0.2f, 0.6f, 0.9f, 0.35f);
    for (i = 0; i < 15; i++)
        for (j = 0; j < 14; j++) {
            GLenum dst = src[j < 10 ? j : j + 1]; /* every factor but SRC_ALPHA_SATURATE */
            float x = 8.0f * (float)i, y = 8.0f * (float)j;
            glBlendFunc(src[i], dst);
            glBegin(GL_QUADS);
            glColor4f(1.0f, 0.5f, 0.0f, 0.1f);
            glVertex2f(x + 1, y + 1);
            glColor4f(0.0f, 1.0f, 0.3f, 0.5f);
            glVertex2f(x + 7, y + 1);
            glColor4f(0.2f, 0.2f, 1.0f, 0.9f);
            glVertex2f(x + 7, y + 7);
            glColor4f(0.8f, 0.8f, 0.8f, 0.7f);
            glVertex2f(x + 1, y + 7);
            glEnd();
        }
    /* Equations, with GL_ONE, GL_ONE and with the usual alpha blend. */
    for (i = 0; i < 5; i++) {
        float x = 24.0f * (float)i;
        glBlendEquation(eqs[i]);
        glBlendFunc(GL_ONE, GL_ONE);
        glColor4f(0.6f, 0.3f, 0.2f, 0.5f);
        glRectf(x + 1, 113, x + 11, 127);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glColor4f(0.1f, 0.7f, 0.9f, 0.6f);
        glRectf(x + 12, 113, x + 23, 127);
    }
    glBlendEquation(GL_FUNC_ADD);
    /* Blending under a colour mask. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f);
    glRectf(100, 100, 119, 111);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    return scene_end(argc, argv);
}
