/* Lambert diffuse alone on a finely tessellated sphere (64 slices x 32
 * stacks, analytic unit normals): one directional light from the upper left
 * front with a warm diffuse colour, a bluish material diffuse, black
 * specular and zero ambient everywhere (model ambient 0), so the colour is
 * max(n.L, 0) x light diffuse x material diffuse, interpolated per vertex.
 * The terminator is visible on the lower right; the unlit part is black. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat r, int slices, int stacks)
{
    int i, j, k;
    for (j = 0; j < stacks; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            double b = 2.0 * PI * i / slices;
            for (k = 1; k >= 0; k--) {
                double a = PI * ((double)(j + k) / stacks - 0.5);
                GLfloat n[3];
                n[0] = (GLfloat)(cos(a) * sin(b));
                n[1] = (GLfloat)sin(a);
                n[2] = (GLfloat)(cos(a) * cos(b));
                glNormal3fv(n);
                glVertex3f(r * n[0], r * n[1], r * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat ldif[4] = {1.0f, 0.92f, 0.75f, 1.0f};
    static const GLfloat mdif[4] = {0.7f, 0.8f, 0.95f, 1.0f};
    static const GLfloat dir[4] = {-0.6f, 0.7f, 0.9f, 0.0f};
    scene_begin(96, 96, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.1, 1.1, -1.1, 1.1, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ldif);
    glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    sphere(1.0f, 64, 32);
    return scene_end(argc, argv);
}
