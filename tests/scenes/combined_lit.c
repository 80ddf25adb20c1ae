/* The GL 1.x extras combined with lighting: a lit, blended (transparent) sphere over a
 * lit floor, a lit polygon-stippled quad, lit geometry drawn only inside a stencil mask,
 * a lit surface with GL_COLOR_MATERIAL alpha cut by the alpha test, and lit stippled
 * lines, all in perspective with fog off. */
#include "scene.h"
#include <math.h>

static void sphere(float r, float alpha)
{
    int i, j;
    glColor4f(0.3f, 0.6f, 1.0f, alpha);
    for (i = 0; i < 10; i++) {
        float a0 = 3.14159f * ((float)i / 10.0f - 0.5f), a1 = 3.14159f * ((float)(i + 1) / 10.0f - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 14; j++) {
            float b = 6.28318f * (float)j / 14.0f;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

static void floor_quads(void)
{
    int i, j;
    glNormal3f(0, 1, 0);
    glBegin(GL_QUADS);
    for (i = -4; i < 4; i++)
        for (j = -4; j < 4; j++) {
            glColor4f(((i + j) & 1) ? 0.9f : 0.3f, 0.5f, 0.4f, 0.25f + 0.09f * (float)(i + 4));
            glVertex3f(0.5f * (float)i, -0.8f, 0.5f * (float)j);
            glVertex3f(0.5f * (float)i, -0.8f, 0.5f * (float)(j + 1));
            glVertex3f(0.5f * (float)(i + 1), -0.8f, 0.5f * (float)(j + 1));
            glVertex3f(0.5f * (float)(i + 1), -0.8f, 0.5f * (float)j);
        }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat lpos[4] = {1.0f, 2.0f, 2.0f, 0.0f};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static GLubyte stipple[128];
    int i;
    for (i = 0; i < 128; i++)
        stipple[i] = (GLubyte)(((i / 8) & 1) ? 0xCC : 0x33);
    scene_begin_buffers(128, 64, OSMESA_RGBA, 24, 8);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -0.5, 0.5, 1.5, 12);
    glMatrixMode(GL_MODELVIEW);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    /* Left: a transparent lit sphere over the lit floor. */
    glViewport(0, 0, 64, 64);
    glLoadIdentity();
    glTranslatef(0, 0, -3.5f);
    glRotatef(25, 1, 0, 0);
    floor_quads();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    sphere(0.6f, 0.45f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    /* Right: a stencil mask from a disc, lit geometry inside it only. */
    glViewport(64, 0, 64, 64);
    glLoadIdentity();
    glTranslatef(0, 0, -3.5f);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0, 0, 0.5f);
    for (i = 0; i <= 24; i++)
        glVertex3f(0.9f * cosf(0.2618f * (float)i), 0.9f * sinf(0.2618f * (float)i), 0.5f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glRotatef(30, 1, 0, 0);
    floor_quads();
    glDisable(GL_STENCIL_TEST);
    /* The alpha test on the lit floor's alpha, over the mask's edge. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    glTranslatef(0, 0.9f, -1.0f);
    floor_quads();
    glDisable(GL_ALPHA_TEST);
    /* A lit, stippled quad and lit stippled lines. */
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(stipple);
    glColor4f(1.0f, 0.8f, 0.2f, 1.0f);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(-1.2f, -0.2f, 0.8f); glVertex3f(-0.2f, -0.2f, 0.8f);
    glVertex3f(-0.2f, 0.6f, 0.8f); glVertex3f(-1.2f, 0.6f, 0.8f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x33FF);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 10; i++)
        glVertex3f(-1.2f + 0.25f * (float)i, 0.9f + 0.2f * sinf((float)i), 0.6f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    return scene_end(argc, argv);
}
