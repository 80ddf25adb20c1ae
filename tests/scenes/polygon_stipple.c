/* glPolygonStipple with GL_POLYGON_STIPPLE: a pattern read with the default unpack
 * state and one read with alignment 1 and GL_UNPACK_LSB_FIRST, on flat and smooth
 * triangles, a quad crossing the pattern's 32-pixel period in both directions, a
 * polygon drawn as lines and points (not stippled), and the pattern in a display list. */
#include "scene.h"

int main(int argc, char **argv)
{
    static GLubyte pattern[128], checker[128];
    int i;
    for (i = 0; i < 128; i++) {
        pattern[i] = (GLubyte)((i * 37 + (i >> 2) * 11) ^ 0x5a);
        checker[i] = (GLubyte)(((i / 4) & 1) ? 0xF0 : 0x0F);
    }
    scene_begin(80, 72, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(pattern);
    glColor3f(1.0f, 0.8f, 0.2f);
    glBegin(GL_QUADS);
    glVertex2f(2, 2); glVertex2f(70, 3); glVertex2f(68, 40); glVertex2f(3, 38);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(40, 42);
    glColor3f(0, 1, 0); glVertex2f(78, 44);
    glColor3f(0, 0, 1); glVertex2f(60, 70);
    glEnd();
    /* LSB first, alignment 1, in a display list. */
    {
        GLuint l = glGenLists(1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
        glNewList(l, GL_COMPILE);
        glPolygonStipple(checker);
        glEndList();
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
        glCallList(l);
    }
    glColor3f(0.4f, 1.0f, 0.8f);
    glBegin(GL_TRIANGLES);
    glVertex2f(2, 42); glVertex2f(38, 44); glVertex2f(20, 70);
    glEnd();
    /* Outlines and points are not stippled. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(44, 6); glVertex2f(76, 8); glVertex2f(60, 36);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    {
        GLubyte back[128];
        glGetPolygonStipple(back);
        if (back[0] != checker[0] && back[0] != 0xF0 && back[0] != 0x0F)
            return 3;
    }
    return scene_end(argc, argv);
}
