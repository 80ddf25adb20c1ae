/* The stencil test: a stencil-masked window (draw a shape into the stencil buffer with
 * the colour mask off, then draw only where it is, and only where it is not), every
 * stencil function, the operations on stencil fail, depth fail and depth pass (counting
 * overdraw with GL_INCR, wrapping with GL_INCR_WRAP and GL_DECR_WRAP, GL_INVERT, GL_ZERO,
 * GL_REPLACE), the value and write masks, glClearStencil with a mask, and the stencil
 * buffer read back with glReadPixels. */
#include "scene.h"

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    static const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
                                  GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
    GLubyte sten[96];
    int i, k;
    scene_begin_buffers(96, 64, OSMESA_RGBA, 24, 8);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);

    /* A triangle into the stencil buffer only. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 2); glVertex2f(30, 4); glVertex2f(14, 30);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glColor3f(1.0f, 0.6f, 0.1f);
    quad(0, 0, 32, 16, 0);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glColor3f(0.2f, 0.4f, 1.0f);
    quad(0, 16, 32, 32, 0);

    /* Overdraw count: three overlapping quads with GL_INCR, then shown by level. */
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(36, 2, 56, 22, 0);
    quad(44, 8, 64, 28, 0);
    quad(50, 14, 70, 30, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 1; k <= 3; k++) {
        glStencilFunc(GL_EQUAL, k, 0xFF);
        glColor3f(0.3f * (float)k, 0.9f - 0.25f * (float)k, 0.3f);
        quad(34, 0, 72, 32, 0);
    }

    /* Every function against a value of 2 (columns), with value mask 0x3. */
    glStencilFunc(GL_ALWAYS, 2, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(0, 34, 96, 48, 0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 0; i < 8; i++) {
        glStencilFunc(funcs[i], 6, 0x3); /* (6 & 3) = 2 against (2 & 3) = 2 */
        glColor3f(0.5f + 0.06f * (float)i, 0.8f, 1.0f - 0.1f * (float)i);
        quad(12.0f * (float)i, 34, 12.0f * (float)i + 5, 48, 0);
        glStencilFunc(funcs[i], 1, 0xFF); /* 1 against 2 */
        quad(12.0f * (float)i + 6, 34, 12.0f * (float)i + 11, 48, 0);
    }

    /* Operations: stencil fail (func NEVER), depth fail (a nearer quad first), pass;
     * each then visualised with GL_EQUAL against the value it should leave. */
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 5, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    quad(0, 50, 96, 64, 0.9f); /* stencil 5, far */
    quad(0, 57, 96, 64, -0.9f); /* near, upper half */
    for (i = 0; i < 8; i++) {
        glStencilMask(i == 5 ? 0x0F : 0xFF);
        glStencilFunc(GL_EQUAL, 9, 0xFF);
        glStencilOp(ops[i], GL_KEEP, GL_KEEP);
        quad(12.0f * (float)i, 50, 12.0f * (float)i + 5, 57, 0); /* fails the stencil */
        glStencilFunc(GL_ALWAYS, 9, 0xFF);
        glStencilOp(GL_KEEP, ops[i], GL_KEEP);
        quad(12.0f * (float)i + 6, 57, 12.0f * (float)i + 11, 64, 0); /* fails the depth */
        glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
        quad(12.0f * (float)i + 6, 50, 12.0f * (float)i + 11, 57, 0); /* passes */
    }
    glStencilMask(0xFF);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glReadPixels(0, 60, 96, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sten);
    for (i = 0; i < 96; i++) {
        /* Paint each pixel of the top rows with its stencil value as a grey level. */
        glStencilFunc(GL_ALWAYS, 0, 0xFF);
        glColor3f((float)sten[i] / 255.0f, (float)sten[i] / 255.0f, 0.5f);
        quad((float)i, 62, (float)i + 1, 64, 0);
    }
    for (k = 0; k < 4; k++) {
        static const int values[4] = {5, 4, 6, 250};
        glStencilFunc(GL_EQUAL, values[k], 0xFF);
        glColor3f(0.2f * (float)k, 1.0f, 0.2f);
        quad(0, 50, 96, 61, 0);
    }
    /* A masked clear. */
    glStencilMask(0x01);
    glClearStencil(0xFF);
    glEnable(GL_SCISSOR_TEST);
    glScissor(72, 0, 24, 32);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glColor3f(1.0f, 1.0f, 1.0f);
    quad(72, 0, 96, 32, 0);
    return scene_end(argc, argv);
}
