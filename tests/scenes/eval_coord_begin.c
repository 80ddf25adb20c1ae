/* Evaluators between glBegin and glEnd: glEvalCoord2f/fv/d/dv making triangles, a
 * triangle fan and a quad strip; glEvalPoint2 making immediate-mode quads (split as
 * llvmpipe splits them); plain glVertex calls mixed in (the evaluated colour applies to
 * the evaluated vertex only: the current colour set before stays current); glEvalCoord1
 * and glEvalCoord2 in one primitive; and calls that emit nothing (outside glBegin/glEnd,
 * or with no vertex map enabled). */
#include "scene.h"

static const GLfloat quad[2][2][3] = {{{0, 0, 0}, {0, 40, 0}}, {{40, 0, 0}, {40, 40, 0}}};
static const GLfloat colors[2][2][4] = {{{1, 0, 0, 1}, {0, 1, 0, 1}},
                                        {{0, 0, 1, 1}, {1, 1, 1, 0.5f}}};
static const GLfloat line[2][3] = {{0, 0, 0}, {40, 10, 0}};

int main(int argc, char **argv)
{
    int i, j;
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(0.8f, 0.8f, 0.2f, 1.0f);

    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &quad[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);

    /* Triangles from glEvalCoord2 in its four forms. */
    glPushMatrix();
    glTranslatef(4.0f, 52.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    {
        GLfloat f[2] = {1.0f, 0.0f};
        GLdouble d[2] = {0.5, 1.0};
        glEvalCoord2f(0.0f, 0.0f);
        glEvalCoord2fv(f);
        glEvalCoord2d(1.0, 1.0);
        glEvalCoord2f(0.0f, 0.1f);
        glEvalCoord2dv(d);
        glEvalCoord2f(0.0f, 0.9f);
    }
    glEnd();
    glPopMatrix();

    /* A fan around an evaluated centre, with plain vertices mixed in: those take the
     * current colour, which the evaluations leave alone. */
    glPushMatrix();
    glTranslatef(48.0f, 52.0f, 0.0f);
    glBegin(GL_TRIANGLE_FAN);
    glEvalCoord2f(0.5f, 0.5f);
    for (i = 0; i <= 8; i++) {
        GLfloat a = (GLfloat)i / 8.0f;
        if (i % 2)
            glVertex2f(40.0f * a, i < 4 ? 0.0f : 40.0f);
        else
            glEvalCoord2f(a, i < 4 ? 0.0f : 1.0f);
    }
    glEnd();
    glPopMatrix();

    /* Quads from glEvalPoint2 over a 4x4 grid. */
    glMapGrid2f(4, 0.0f, 1.0f, 4, 0.0f, 1.0f);
    glPushMatrix();
    glTranslatef(4.0f, 4.0f, 0.0f);
    glBegin(GL_QUADS);
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            if ((i + j) % 3 == 0)
                continue;
            glEvalPoint2(i, j);
            glEvalPoint2(i + 1, j);
            glEvalPoint2(i + 1, j + 1);
            glEvalPoint2(i, j + 1);
        }
    glEnd();
    glPopMatrix();

    /* A quad strip across the patch, then a 1-D line in the same glBegin as 2-D points. */
    glPushMatrix();
    glTranslatef(48.0f, 4.0f, 0.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 6; i++) {
        GLfloat u = (GLfloat)i / 6.0f;
        glEvalCoord2f(u, 0.2f + 0.1f * u);
        glEvalCoord2f(u, 0.7f - 0.1f * u);
    }
    glEnd();
    glPopMatrix();

    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 2, &line[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glPushMatrix();
    glTranslatef(86.0f, 8.0f, 0.0f);
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    for (i = 0; i <= 10; i++) {
        glEvalCoord1f((GLfloat)i / 10.0f);
        glEvalCoord2f((GLfloat)i / 10.0f, 0.75f);
    }
    glEnd();
    glPopMatrix();

    /* Nothing: an evaluation outside glBegin/glEnd, and one with no vertex map. */
    glEvalCoord2f(0.5f, 0.5f);
    glDisable(GL_MAP2_VERTEX_3);
    glPushMatrix();
    glTranslatef(86.0f, 52.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glEvalCoord2f(0.0f, 0.0f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(36.0f, 0.0f);
    glVertex2f(18.0f, 36.0f);
    glEnd();
    glPopMatrix();
    return scene_end(argc, argv);
}
