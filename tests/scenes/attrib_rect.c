/* glPushAttrib / glPopAttrib and glRect: each column changes state inside a push of
 * one attribute group, draws, pops and draws again with glRect{s,i,f,d}[v], so the
 * restored state shows in the second rectangle: the current colour (GL_CURRENT_BIT),
 * the colour mask and clear colour (GL_COLOR_BUFFER_BIT), the scissor box
 * (GL_SCISSOR_BIT), the depth function and mask (GL_DEPTH_BUFFER_BIT), the viewport
 * (GL_VIEWPORT_BIT), enables (GL_ENABLE_BIT), lighting and shading (GL_LIGHTING_BIT),
 * polygon mode and culling (GL_POLYGON_BIT), line and point sizes, nested pushes, and
 * GL_ALL_ATTRIB_BITS; plus underflow and overflow, which change nothing. */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLfloat red[4] = {1.0f, 0.2f, 0.2f, 1.0f};
    static const GLint iv1[2] = {40, 4}, iv2[2] = {48, 14};
    static const GLdouble dv1[2] = {52.5, 4.5}, dv2[2] = {60.5, 14.5};
    int i;
    scene_begin(96, 64, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* GL_CURRENT_BIT */
    glColor3f(0.2f, 0.9f, 0.2f);
    glPushAttrib(GL_CURRENT_BIT);
    glColor3f(0.9f, 0.9f, 0.2f);
    glRectf(2, 4, 10, 14);
    glPopAttrib();
    glRecti(2, 16, 10, 26);

    /* GL_COLOR_BUFFER_BIT: colour mask */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glColor3f(1, 1, 1);
    glRects(14, 4, 22, 14);
    glPopAttrib();
    glRectd(14.0, 16.0, 22.0, 26.0);

    /* GL_SCISSOR_BIT */
    glPushAttrib(GL_SCISSOR_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(26, 0, 4, 64);
    glColor3f(0.8f, 0.4f, 1.0f);
    glRectf(26, 4, 34, 14);
    glPopAttrib();
    glRectf(26, 16, 34, 26);

    /* vector forms */
    glColor3f(1.0f, 0.6f, 0.2f);
    glRectiv(iv1, iv2);
    glRectdv(dv1, dv2);

    /* GL_DEPTH_BUFFER_BIT and GL_ENABLE_BIT: depth test and function */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(64, 2, 0); glVertex3f(94, 2, 0); glVertex3f(94, 28, 0); glVertex3f(64, 28, 0);
    glEnd();
    glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT);
    glDepthFunc(GL_ALWAYS);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.8f, 1.0f);
    glRectf(66, 4, 76, 26); /* drawn over the grey quad */
    glPopAttrib();
    glBegin(GL_QUADS); /* at z = -0.5 (behind): rejected by the restored GL_LESS */
    glVertex3f(80, 4, 0.5f); glVertex3f(92, 4, 0.5f); glVertex3f(92, 26, 0.5f); glVertex3f(80, 26, 0.5f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* GL_VIEWPORT_BIT */
    glPushAttrib(GL_VIEWPORT_BIT);
    glViewport(0, 32, 48, 32);
    glColor3f(0.5f, 1.0f, 0.5f);
    glRectf(0, 0, 24, 32); /* a quarter of the window: the viewport squeezes it */
    glPopAttrib();
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(50, 34, 54, 38);

    /* GL_POLYGON_BIT and GL_LINE_BIT, nested */
    glPushAttrib(GL_POLYGON_BIT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glPushAttrib(GL_LINE_BIT);
    glLineWidth(3.0f);
    glColor3f(1.0f, 0.3f, 0.6f);
    glRectf(58, 34, 72, 46);
    glPopAttrib();
    glRectf(58, 50, 72, 60); /* outlined, one pixel wide */
    glPopAttrib();
    glRectf(76, 50, 80, 54); /* filled again */

    /* GL_LIGHTING_BIT: a lit rectangle, then the same unlit after the pop */
    glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glRectf(82, 34, 94, 44);
    glPopAttrib();
    glColor3f(0.9f, 0.9f, 0.9f);
    glRectf(82, 48, 94, 60);

    /* Underflow and overflow change nothing; GL_ALL_ATTRIB_BITS restores everything. */
    glPopAttrib();
    for (i = 0; i < 20; i++)
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    glColor3f(0, 0, 0);
    glClearColor(1, 0, 0, 1);
    for (i = 0; i < 16; i++)
        glPopAttrib();
    glPopAttrib();
    while (glGetError() != GL_NO_ERROR) {
    }
    glRectf(76, 56, 80, 60); /* white again */
    return scene_end(argc, argv);
}
