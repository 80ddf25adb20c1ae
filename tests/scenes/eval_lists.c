/* Evaluators in display lists: glMap2f, glMapGrid2f, glEnable and glEvalMesh2 compiled
 * with GL_COMPILE (the control points are copied when the list is compiled, so changing
 * the array afterwards changes nothing) and called twice; glBegin/glEvalCoord1f/glEnd
 * and glEvalPoint1 compiled; glMap1d and glMapGrid1d compiled; a list compiled with
 * GL_COMPILE_AND_EXECUTE drawing a mesh at once and again when called; and a nested
 * list. */
#include "scene.h"

static GLfloat net[3][3][3];
static const GLfloat colors[2][2][4] = {{{1, 0.3f, 0.2f, 1}, {0.9f, 0.9f, 0.2f, 1}},
                                        {{0.2f, 0.5f, 1, 1}, {0.3f, 1, 0.6f, 1}}};

int main(int argc, char **argv)
{
    static const GLdouble wave[5][3] = {{0, 0, 0}, {10, 30, 0}, {20, -20, 0},
                                        {30, 30, 0}, {40, 0, 0}};
    GLuint mesh, curve, grid_points, now, nested;
    int i, j;
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.06f, 0.06f, 0.06f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);

    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            net[i][j][0] = 18.0f * (GLfloat)i;
            net[i][j][1] = 18.0f * (GLfloat)j + (GLfloat)(10 * (i == 1 && j == 1));
            net[i][j][2] = 0.0f;
        }
    mesh = glGenLists(1);
    glNewList(mesh, GL_COMPILE);
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 9, 3, 0.0f, 1.0f, 3, 3, &net[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glMapGrid2f(6, 0.0f, 1.0f, 6, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 6);
    glEndList();
    /* Compiled: nothing drawn yet, and the list keeps its own copy of the points. */
    net[1][1][1] = -40.0f;
    glPushMatrix();
    glTranslatef(4.0f, 4.0f, 0.0f);
    glCallList(mesh);
    glTranslatef(0.0f, 50.0f, 0.0f);
    glCallList(mesh);
    glPopMatrix();
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_3);

    curve = glGenLists(1);
    glNewList(curve, GL_COMPILE);
    glMap1d(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 5, &wave[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor4f(1.0f, 0.6f, 0.1f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 20; i++)
        glEvalCoord1f((GLfloat)i / 20.0f);
    glEnd();
    glEndList();
    glPushMatrix();
    glTranslatef(44.0f, 14.0f, 0.0f);
    glCallList(curve);
    glPopMatrix();

    grid_points = glGenLists(1);
    glNewList(grid_points, GL_COMPILE);
    glMapGrid1d(10, 0.0, 1.0);
    glColor4f(0.4f, 0.9f, 1.0f, 1.0f);
    glPointSize(2.0f);
    glBegin(GL_POINTS);
    for (i = 0; i <= 10; i++)
        glEvalPoint1(i);
    glEnd();
    glEndList();
    glPushMatrix();
    glTranslatef(44.0f, 44.0f, 0.0f);
    glCallList(grid_points);
    glPopMatrix();

    /* Drawn while it is compiled, and again when called. */
    glPushMatrix();
    glTranslatef(86.0f, 10.0f, 0.0f);
    now = glGenLists(1);
    glNewList(now, GL_COMPILE_AND_EXECUTE);
    glColor4f(0.9f, 0.3f, 0.9f, 1.0f);
    glMapGrid1f(16, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 16);
    glEndList();
    glTranslatef(0.0f, 30.0f, 0.0f);
    glCallList(now);
    glPopMatrix();

    nested = glGenLists(1);
    glNewList(nested, GL_COMPILE);
    glPushMatrix();
    glTranslatef(86.0f, 70.0f, 0.0f);
    glScalef(1.0f, 0.5f, 1.0f);
    glCallList(grid_points);
    glPopMatrix();
    glEndList();
    glCallList(nested);
    if (glGetError() != GL_NO_ERROR)
        return 3;
    return scene_end(argc, argv);
}
