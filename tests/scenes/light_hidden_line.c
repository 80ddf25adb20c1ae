/* The lecture's hidden-line drawing of a height field z = 0.6 sin(2x)
 * cos(2y) on a 14x14 grid of GL_QUAD_STRIP rows, in perspective
 * (glFrustum) with the depth test on. Left: the mesh drawn only in GL_LINE
 * mode, so the far side's lines show through. Right: first filled in the
 * background colour with lighting off, GL_POLYGON_OFFSET_FILL and
 * glPolygonOffset(1, 1), which pushes the fill slightly back; then drawn
 * again in GL_LINE mode with lighting on (analytic normals, two-sided),
 * so each line passes the depth test against its own offset fill but not
 * behind nearer parts of the surface. */
#include "scene.h"
#include <math.h>

static void mesh(int n)
{
    int i, j, k;
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            for (k = 1; k >= 0; k--) {
                double x = -1.5 + 3.0 * i / n, y = -1.5 + 3.0 * (j + k) / n;
                double dx = 1.2 * cos(2.0 * x) * cos(2.0 * y), dy = -1.2 * sin(2.0 * x) * sin(2.0 * y);
                glNormal3f((GLfloat)-dx, (GLfloat)-dy, 1.0f);
                glVertex3f((GLfloat)x, (GLfloat)y, (GLfloat)(0.6 * sin(2.0 * x) * cos(2.0 * y)));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat dif[4] = {1.0f, 0.9f, 0.5f, 1.0f}, back[4] = {0.4f, 0.8f, 1.0f, 1.0f};
    int p;
    scene_begin(160, 80, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.42, 0.42, -0.42, 0.42, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glTranslatef(0.0f, 0.1f, -6.8f);
    glRotatef(-72.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glClearColor(0.05f, 0.12f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glEnable(GL_LIGHT0);
    for (p = 0; p < 2; p++) {
        glViewport(80 * p, 0, 80, 80);
        if (p == 1) {
            glDisable(GL_LIGHTING);
            glColor3f(0.05f, 0.12f, 0.2f);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
            mesh(14);
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        glEnable(GL_LIGHTING);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        mesh(14);
    }
    return scene_end(argc, argv);
}
