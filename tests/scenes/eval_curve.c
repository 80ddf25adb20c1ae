/* Evaluators, one parameter: a cubic Bezier curve (GL_MAP1_VERTEX_3) with a colour map
 * (GL_MAP1_COLOR_4) drawn by glEvalMesh1 as GL_LINE and GL_POINT, over the whole grid and
 * a part of it; glEvalMesh1 before any glMapGrid1 (Mesa's grid step is then 0, so every
 * point lands on u1); a rational quadratic (GL_MAP1_VERTEX_4, a quarter circle) through
 * glEvalCoord1f/fv/d between glBegin and glEnd; a quintic from glMap1d with a padded
 * stride and a domain of [2, 5], through glEvalPoint1 on a glMapGrid1d grid; and a
 * constant-colour curve (colour map disabled); and a lit curve whose normals come from a
 * GL_MAP1_NORMAL map. */
#include "scene.h"

static const GLfloat cubic[4][3] = {{6, 50, 0}, {18, 94, 0}, {44, 4, 0}, {60, 60, 0}};
static const GLfloat colors[4][4] = {
    {1.0f, 0.1f, 0.1f, 1.0f}, {0.1f, 1.0f, 0.1f, 1.0f},
    {0.1f, 0.2f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.2f, 1.0f}};

int main(int argc, char **argv)
{
    const float r = 0.70710678f;
    /* x, y, z, w of a quarter circle of radius 24 about (100, 68), weights 1, r, 1. */
    GLfloat arc[3][4] = {{124, 68, 0, 1}, {124 * r, 92 * r, 0, r}, {100, 92, 0, 1}};
    /* Five values a point, the last two padding, for glMap1d's stride. */
    GLdouble quintic[6][5] = {{70, 4, 0, -1, -1}, {78, 40, 0, -1, -1}, {90, -10, 0, -1, -1},
                              {102, 44, 0, -1, -1}, {114, 0, 0, -1, -1}, {124, 30, 0, -1, -1}};
    int i;
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &cubic[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 4, &colors[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);

    /* No glMapGrid1 yet: every point is the start of the curve. */
    glPointSize(5.0f);
    glEvalMesh1(GL_POINT, 0, 6);

    glMapGrid1f(24, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 24);
    glPointSize(3.0f);
    glPushMatrix();
    glTranslatef(4.0f, -34.0f, 0.0f);
    glEvalMesh1(GL_POINT, 0, 24);
    glPopMatrix();
    /* Part of the grid, on a grid whose steps do not add up to 1 exactly. */
    glMapGrid1f(7, 0.1f, 0.9f);
    glPushMatrix();
    glTranslatef(2.0f, -6.0f, 0.0f);
    glEvalMesh1(GL_LINE, 2, 6);
    glPopMatrix();

    /* A constant colour: the colour map off, the current colour used. */
    glDisable(GL_MAP1_COLOR_4);
    glColor4f(0.9f, 0.6f, 0.3f, 1.0f);
    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 3, &arc[0][0]);
    glEnable(GL_MAP1_VERTEX_4); /* VERTEX_4 wins over VERTEX_3 */
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 16; i++) {
        GLfloat u = (GLfloat)i / 16.0f;
        if (i % 3 == 0)
            glEvalCoord1f(u);
        else if (i % 3 == 1)
            glEvalCoord1fv(&u);
        else
            glEvalCoord1d((GLdouble)u);
    }
    glEnd();
    glDisable(GL_MAP1_VERTEX_4);

    glColor4f(0.5f, 0.9f, 1.0f, 1.0f);
    glMap1d(GL_MAP1_VERTEX_3, 2.0, 5.0, 5, 6, &quintic[0][0]);
    glMapGrid1d(30, 2.0, 5.0);
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    for (i = 0; i <= 30; i++)
        glEvalPoint1(i);
    glEnd();
    glPushMatrix();
    glTranslatef(0.0f, 34.0f, 0.0f);
    glEvalMesh1(GL_LINE, 0, 30);
    glPopMatrix();

    /* Lit by the default light 0, with normals turning from +x through +z to -x. */
    {
        static const GLfloat normals[3][3] = {{1, 0, 0.2f}, {0, 0, 2}, {-1, 0.3f, 0.2f}};
        static const GLfloat lit_line[2][3] = {{66, 82, 0}, {96, 94, 0}};
        glMap1f(GL_MAP1_NORMAL, 0.0f, 1.0f, 3, 3, &normals[0][0]);
        glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &lit_line[0][0]);
        glEnable(GL_MAP1_NORMAL);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glLineWidth(3.0f);
        glMapGrid1f(12, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, 12);
    }
    return scene_end(argc, argv);
}
