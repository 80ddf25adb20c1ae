/* glViewport smaller than and offset within the window, with odd sizes. The
 * same smooth-coloured picture (a quad filling clip space exactly, a smaller
 * triangle, and a triangle sticking out of clip space, which must be cut at
 * the viewport edge and not drawn into the rest of the window) is drawn into
 * five viewports with an identity projection: 40x30 at the origin, 23x17 at
 * (45, 3), a 7x21 column at (72, 2), 31x19 at (3, 36), and 41x32 at (40, 25)
 * reaching the top-right window corner (drawn scaled by 0.9). */
#include "scene.h"

static void picture(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.2f, 0.5f); glVertex2f(-1.0f, -1.0f);
    glColor3f(0.5f, 0.2f, 0.2f); glVertex2f(1.0f, -1.0f);
    glColor3f(0.2f, 0.5f, 0.2f); glVertex2f(1.0f, 1.0f);
    glColor3f(0.4f, 0.4f, 0.4f); glVertex2f(-1.0f, 1.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.8f, -0.7f);
    glColor3f(0, 1, 0); glVertex2f(0.6f, -0.5f);
    glColor3f(0, 0, 1); glVertex2f(-0.2f, 0.8f);
    glColor3f(1, 1, 0); glVertex2f(0.3f, 0.2f);
    glColor3f(0, 1, 1); glVertex2f(2.5f, 0.6f);
    glColor3f(1, 0, 1); glVertex2f(0.7f, 3.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(81, 57, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 40, 30);
    picture();
    glViewport(45, 3, 23, 17);
    picture();
    glViewport(72, 2, 7, 21);
    picture();
    glViewport(3, 36, 31, 19);
    picture();
    glViewport(40, 25, 41, 32);   /* reaches the top-right window corner */
    glScalef(0.9f, 0.9f, 1.0f);
    picture();
    return scene_end(argc, argv);
}
