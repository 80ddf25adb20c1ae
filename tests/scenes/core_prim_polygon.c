/* GL_POLYGON (a convex hexagon) with distinct per-vertex colours, smooth on
 * the left and flat on the right. Unlike every other primitive, a flat-shaded
 * polygon takes the colour of its FIRST vertex. The smooth hexagon shows how
 * it is split into triangles (Mesa: a fan from the first vertex). Below each
 * hexagon a two-vertex polygon must draw nothing and a three-vertex polygon
 * draws one triangle. */
#include "scene.h"

static const GLfloat pal[6][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}
};
static const GLfloat hex[6][2] = {
    {6, 12}, {18, 10}, {29, 16}, {30, 30}, {16, 37}, {4, 28}
};

static void poly(GLfloat x0)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        glColor3fv(pal[i]);
        glVertex2f(x0 + hex[i][0], hex[i][1]);
    }
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(x0, 0.0f);
    glVertex2f(x0 + 30.0f, 8.0f);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3fv(pal[4]); glVertex2f(x0 + 2.0f, 1.0f);
    glColor3fv(pal[5]); glVertex2f(x0 + 28.0f, 2.0f);
    glColor3fv(pal[3]); glVertex2f(x0 + 12.0f, 8.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(67, 41, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.2f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    poly(0.0f);
    glShadeModel(GL_FLAT);
    poly(34.0f);
    return scene_end(argc, argv);
}
