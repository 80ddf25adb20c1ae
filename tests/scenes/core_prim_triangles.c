/* GL_TRIANGLES with a distinct colour at every vertex: the left half is
 * smooth shaded (colours blend across each triangle), the right half flat
 * shaded (each triangle takes the colour of its third vertex, the provoking
 * vertex). Both windings are used, and two trailing vertices that do not make
 * a whole triangle must be ignored. */
#include "scene.h"

static const GLfloat pal[8][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}
};

static void tris(GLfloat x0)
{
    glBegin(GL_TRIANGLES);
    glColor3fv(pal[0]); glVertex2f(x0 + 2.0f, 2.0f);
    glColor3fv(pal[1]); glVertex2f(x0 + 30.0f, 6.0f);
    glColor3fv(pal[2]); glVertex2f(x0 + 12.0f, 24.0f);
    /* clockwise */
    glColor3fv(pal[3]); glVertex2f(x0 + 4.0f, 28.0f);
    glColor3fv(pal[4]); glVertex2f(x0 + 31.0f, 43.0f);
    glColor3fv(pal[5]); glVertex2f(x0 + 30.0f, 18.0f);
    glColor3fv(pal[6]); glVertex2f(x0 + 3.0f, 43.0f);
    glColor3fv(pal[7]); glVertex2f(x0 + 1.0f, 30.0f);
    glColor3fv(pal[2]); glVertex2f(x0 + 20.0f, 44.0f);
    /* incomplete */
    glColor3fv(pal[6]); glVertex2f(x0 + 0.0f, 0.0f);
    glColor3fv(pal[6]); glVertex2f(x0 + 33.0f, 0.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(67, 45, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    tris(0.0f);
    glShadeModel(GL_FLAT);
    tris(34.0f);
    return scene_end(argc, argv);
}
