/* Line clipping: smooth coloured lines of width 1 and 3 cross the left,
 * right, bottom and top edges of the window (pixel-exact ortho), some with
 * both ends outside so only a middle piece is visible, some entirely outside
 * and invisible; further lines slope in z through the near and the far plane
 * and are cut where they leave the depth range. */
#include "scene.h"

int main(int argc, char **argv)
{
    int i;
    scene_begin(67, 49, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.2f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 2; i++) {
        GLfloat o = (GLfloat)i * 4.0f;
        glLineWidth(i ? 3.0f : 1.0f);
        glBegin(GL_LINES);
        glColor3f(1, 0, 0); glVertex2f(-20.0f, 3.5f + o);     /* left */
        glColor3f(0, 1, 0); glVertex2f(30.5f, 9.25f + o);
        glColor3f(0, 0, 1); glVertex2f(40.5f, 5.5f + o);      /* right */
        glColor3f(1, 1, 0); glVertex2f(90.0f, 20.5f + o);
        glColor3f(0, 1, 1); glVertex2f(10.5f + o, 20.0f);     /* bottom */
        glColor3f(1, 0, 1); glVertex2f(3.25f + o, -30.0f);
        glColor3f(1, 1, 1); glVertex2f(50.5f + o, 30.5f);     /* top */
        glColor3f(1, 0.5f, 0); glVertex2f(60.0f + o, 70.0f);
        glColor3f(0, 1, 0); glVertex2f(-40.0f, 60.0f - o);    /* both ends out */
        glColor3f(1, 0, 0); glVertex2f(100.0f, 20.0f - o);
        glColor3f(1, 1, 1); glVertex2f(-5.0f, -3.0f);         /* fully out */
        glColor3f(1, 1, 1); glVertex2f(-1.0f, 80.0f);
        glEnd();
    }
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex3f(5.5f, 30.5f, 0.0f);        /* near */
    glColor3f(0, 0, 1); glVertex3f(40.5f, 44.5f, 3.0f);
    glColor3f(0, 1, 1); glVertex3f(12.5f, 25.5f, 0.5f);       /* far */
    glColor3f(1, 0, 0); glVertex3f(60.5f, 40.5f, -2.0f);
    glEnd();
    return scene_end(argc, argv);
}
