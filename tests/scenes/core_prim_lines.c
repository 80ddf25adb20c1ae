/* GL_LINES with a distinct colour at every vertex: the upper half is drawn
 * with smooth shading (colours ramp along each segment), the lower half with
 * flat shading (each segment takes the colour of its second vertex, the
 * provoking vertex). Segments go in x-major, y-major and diagonal directions
 * in both senses; an odd trailing vertex must be ignored. */
#include "scene.h"

static const GLfloat pal[9][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1},
    {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}, {0.5f, 0, 1}
};

static void segs(GLfloat y0)
{
    glBegin(GL_LINES);
    glColor3fv(pal[0]); glVertex2f(2.5f, y0 + 1.5f);
    glColor3fv(pal[1]); glVertex2f(30.5f, y0 + 3.5f);
    glColor3fv(pal[2]); glVertex2f(60.5f, y0 + 6.5f);
    glColor3fv(pal[3]); glVertex2f(34.5f, y0 + 6.5f);
    glColor3fv(pal[4]); glVertex2f(4.5f, y0 + 5.5f);
    glColor3fv(pal[5]); glVertex2f(10.5f, y0 + 19.5f);
    glColor3fv(pal[6]); glVertex2f(62.5f, y0 + 18.5f);
    glColor3fv(pal[7]); glVertex2f(44.5f, y0 + 8.5f);
    glColor3fv(pal[8]); glVertex2f(14.0f, y0 + 18.0f);
    glColor3fv(pal[0]); glVertex2f(40.0f, y0 + 9.0f);
    glColor3fv(pal[1]); glVertex2f(20.5f, y0 + 10.5f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(64, 44, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    segs(22.0f);
    glShadeModel(GL_FLAT);
    segs(0.0f);
    return scene_end(argc, argv);
}
