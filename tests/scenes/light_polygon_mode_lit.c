/* Lit polygons drawn in GL_LINE and GL_POINT mode: each edge or point gets
 * the lit vertex colours, as a filled polygon would. Panels, left to right,
 * the first three a 12 x 6 sphere with the depth test off:
 * GL_FRONT_AND_BACK GL_LINE, smooth (back edges show too, lit with the
 * front material and their own normals: one-sided lighting); the same flat
 * (each quad's edges in its provoking vertex's lit colour); GL_FRONT
 * GL_POINT with GL_CULL_FACE(GL_BACK), so only the front hemisphere's
 * vertices, size 2. Last: GL_FRONT GL_FILL with GL_BACK GL_LINE under
 * two-sided lighting with a red back material, depth test on, on a 16 x 8
 * sphere with a quarter wedge of longitudes left out towards the viewer,
 * so the inner back faces show through the gap as red lit lines. The
 * sphere's pole quads are degenerate (two corners at the pole). */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(int slices, int stacks, int cut)
{
    int i, j, k;
    for (j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            double b = (cut ? 1.5 : 2.0) * PI * i / slices + (cut ? 1.0 : 0.2);
            for (k = 1; k >= 0; k--) {
                double a = PI * ((double)(j + k) / stacks - 0.5);
                GLfloat n[3];
                n[0] = (GLfloat)(cos(a) * sin(b));
                n[1] = (GLfloat)sin(a);
                n[2] = (GLfloat)(cos(a) * cos(b));
                glNormal3fv(n);
                glVertex3f(0.9f * n[0], 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.5f, 0.6f, 1.0f, 0.0f}, spec[4] = {0.6f, 0.6f, 0.6f, 1};
    static const GLfloat dif[4] = {0.5f, 0.8f, 0.6f, 1}, red[4] = {0.95f, 0.2f, 0.15f, 1};
    scene_begin(160, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glViewport(0, 0, 40, 40);
    sphere(12, 6, 0);
    glShadeModel(GL_FLAT);
    glViewport(40, 0, 40, 40);
    sphere(12, 6, 0);
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPointSize(2.0f);
    glEnable(GL_CULL_FACE);
    glViewport(80, 0, 40, 40);
    sphere(12, 6, 0);
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_BACK, GL_DIFFUSE, red);
    glEnable(GL_DEPTH_TEST);
    glViewport(120, 0, 40, 40);
    sphere(16, 8, 1);
    return scene_end(argc, argv);
}
