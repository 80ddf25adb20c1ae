/* Which material two-sided lighting picks: the face's window-space winding
 * against glFrontFace. Each row holds, left to right, a CCW quad and a CW
 * quad with normals towards the viewer (+z), then a CCW and a CW triangle
 * with normals away from it (-z); the normals lean a little per vertex
 * (GL_NORMALIZE on) so each shape has a gradient. Rows, bottom to top:
 * TWO_SIDE off; TWO_SIDE on; TWO_SIDE on with glFrontFace(GL_CW); TWO_SIDE
 * on under a projection that flips y, which swaps every face's facing.
 * Front material red-orange, back material blue (alpha 0.55, stored in the
 * alpha channel). A back face lit with the reversed normal, or a front face
 * with a normal away from the light, gets only ambient. */
#include "scene.h"

static void shape(GLfloat x0, int cw, int tri, GLfloat nz)
{
    static const GLfloat q[4][2] = {{0, 0}, {24, 0}, {24, 20}, {0, 20}};
    int i, n = tri ? 3 : 4;
    glBegin(tri ? GL_TRIANGLES : GL_QUADS);
    for (i = 0; i < n; i++) {
        int k = cw ? n - 1 - i : i;
        GLfloat x = tri && k == 2 ? 12.0f : q[k][0], y = q[k][1];
        glNormal3f((x - 12.0f) / 16.0f, (y - 10.0f) / 16.0f, nz);
        glVertex2f(x0 + x, 2.0f + y);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat front[4] = {0.9f, 0.35f, 0.15f, 1.0f}, back[4] = {0.15f, 0.4f, 0.9f, 0.55f};
    static const GLfloat dir[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    int r, s;
    scene_begin(120, 96, OSMESA_RGBA);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    for (r = 0; r < 4; r++) {
        glViewport(0, 24 * r, 120, 24);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (r == 3)
            glOrtho(0.0, 120.0, 24.0, 0.0, -1.0, 1.0);
        else
            glOrtho(0.0, 120.0, 0.0, 24.0, -1.0, 1.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, r > 0);
        glFrontFace(r == 2 ? GL_CW : GL_CCW);
        for (s = 0; s < 4; s++)
            shape(3.0f + 30.0f * (GLfloat)s, s & 1, s >= 2, s >= 2 ? -1.0f : 1.0f);
    }
    return scene_end(argc, argv);
}
