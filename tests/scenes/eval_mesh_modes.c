/* Evaluators, two parameters, unlit: a 3x4 patch with a GL_MAP2_COLOR_4 map drawn by
 * glEvalMesh2 as GL_FILL, GL_LINE and GL_POINT; part of the grid (i1, j1 > 0) on a
 * glMapGrid2d grid with a reversed u range; glEvalMesh2(GL_POINT) before any glMapGrid2
 * (every point at (u1, v1) in Mesa); a 3x3 patch from glMap2d with GL_AUTO_NORMAL on, whose points
 * come from the de Casteljau scheme; texture-coordinate and index maps enabled beside
 * them (stored, no visible effect); and meshes that draw nothing (i2 < i1, no vertex
 * map). */
#include "scene.h"

static GLfloat net[3][4][3];
static const GLfloat corner_colors[2][2][4] = {
    {{1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.9f, 0.3f, 1.0f}},
    {{0.2f, 0.4f, 1.0f, 1.0f}, {1.0f, 0.9f, 0.2f, 1.0f}}};

int main(int argc, char **argv)
{
    static const GLfloat tex[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};
    static const GLfloat index[2][1] = {{1}, {5}};
    GLdouble small[3][3][3];
    int i, j;
    scene_begin(160, 120, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) {
            net[i][j][0] = 2.0f + 22.0f * (GLfloat)i + 3.0f * (GLfloat)(j % 2);
            net[i][j][1] = 2.0f + 17.0f * (GLfloat)j + 6.0f * (GLfloat)(i == 1);
            net[i][j][2] = 0.0f;
        }
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 12, 3, 0.0f, 1.0f, 3, 4, &net[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &corner_colors[0][0][0]);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 2, 2, &tex[0][0][0]);
    glMap1f(GL_MAP1_INDEX, 0.0f, 1.0f, 1, 2, &index[0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_MAP1_INDEX);

    /* Before glMapGrid2: all the points at (u1, v1), one 4-pixel point. */
    glPointSize(4.0f);
    glPushMatrix();
    glTranslatef(140.0f, 100.0f, 0.0f);
    glEvalMesh2(GL_POINT, 0, 3, 0, 3);
    glPopMatrix();
    glPointSize(1.0f);

    glMapGrid2f(10, 0.0f, 1.0f, 8, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 10, 0, 8);
    glPushMatrix();
    glTranslatef(54.0f, 0.0f, 0.0f);
    glEvalMesh2(GL_LINE, 0, 10, 0, 8);
    glTranslatef(54.0f, 0.0f, 0.0f);
    glEvalMesh2(GL_POINT, 0, 10, 0, 8);
    glPopMatrix();

    /* Part of a grid whose u runs from 1 down to 0. */
    glMapGrid2d(12, 1.0, 0.0, 6, 0.0, 1.0);
    glPushMatrix();
    glTranslatef(0.0f, 64.0f, 0.0f);
    glEvalMesh2(GL_FILL, 2, 9, 1, 5);
    glTranslatef(54.0f, 0.0f, 0.0f);
    glEvalMesh2(GL_LINE, 3, 12, 0, 4);
    /* Nothing: an empty range, and a mode with no vertex map. */
    glEvalMesh2(GL_FILL, 5, 4, 0, 6);
    glDisable(GL_MAP2_VERTEX_3);
    glEvalMesh2(GL_FILL, 0, 12, 0, 6);
    glPopMatrix();

    /* A 3x3 patch from glMap2d through the de Casteljau scheme (GL_AUTO_NORMAL, unlit). */
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            small[i][j][0] = 110.0 + 20.0 * i + 4.0 * (j == 1);
            small[i][j][1] = 62.0 + 14.0 * j - 8.0 * (i == 1);
            small[i][j][2] = 0.25 * (i - j);
        }
    glMap2d(GL_MAP2_VERTEX_3, 0.0, 1.0, 9, 3, 0.0, 1.0, 3, 3, &small[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(7, 0.0f, 1.0f, 7, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 7, 0, 7);
    glPushMatrix();
    glTranslatef(-4.0f, 26.0f, 0.0f);
    glEvalMesh2(GL_LINE, 0, 7, 0, 7);
    glPopMatrix();
    return scene_end(argc, argv);
}
