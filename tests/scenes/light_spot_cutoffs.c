/* Spotlight cutoff and exponent pairs, one 40x40 panel each on a 20x20-quad
 * plane with the light 0.6 above it. Top row, left to right: cutoff 180
 * with a tilted spot direction and exponent 20 set (both must be ignored:
 * a plain point light); cutoff 0 aimed straight down at a grid vertex
 * (Mesa's test is strict, -L.s > cos(cutoff), so not even the vertex right
 * under the light is lit: only ambient remains); cutoff 90, exponent 0,
 * aimed along +x parallel to the plane with the light right above the grid
 * column x = 0: the half plane ahead is lit with a hard edge, and that
 * column, at exactly 90 degrees, stays unlit (strict test again; Mesa also
 * clamps cos(90) to 0). Bottom row: cutoff 90, exponent 3, aimed
 * (0, 1, -1); cutoff 20, exponent 0, a hard-edged ellipse; cutoff 60,
 * exponent 40, a narrow soft spot well inside its cutoff. */
#include "scene.h"

static void plane(int n)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)n;
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)(j + 1) / (GLfloat)n, 0.0f);
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)j / (GLfloat)n, 0.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    /* x, y of the light; spot direction; cutoff; exponent */
    static const GLfloat s[6][7] = {
        {0.0f, 0.0f, 1.0f, 0.0f, -1.0f, 180.0f, 20.0f},
        {0.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f},
        {0.0f, 0.05f, 1.0f, 0.0f, 0.0f, 90.0f, 0.0f},
        {0.0f, -0.5f, 0.0f, 1.0f, -1.0f, 90.0f, 3.0f},
        {-0.3f, 0.1f, 0.3f, 0.0f, -1.0f, 20.0f, 0.0f},
        {0.1f, 0.2f, 0.0f, 0.0f, -1.0f, 60.0f, 40.0f}
    };
    static const GLfloat mdif[4] = {0.85f, 0.8f, 0.6f, 1.0f};
    int p;
    scene_begin(120, 80, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    for (p = 0; p < 6; p++) {
        GLfloat pos[4];
        pos[0] = s[p][0];
        pos[1] = s[p][1];
        pos[2] = 0.6f;
        pos[3] = 1.0f;
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, &s[p][2]);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, s[p][5]);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, s[p][6]);
        glViewport(40 * (p % 3), 40 - 40 * (p / 3), 40, 40);
        plane(20);
    }
    return scene_end(argc, argv);
}
