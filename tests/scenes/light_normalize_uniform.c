/* GL_NORMALIZE and GL_RESCALE_NORMAL under a uniformly scaled modelview.
 * Columns: neither, GL_NORMALIZE, GL_RESCALE_NORMAL. Rows: the modelview
 * scales by 0.5 (bottom) and by 2 (top); the sphere's object radius is
 * divided by the scale so every sphere has the same size on screen, and
 * its normals are unit length in object space. With neither, the eye-space
 * normals have length 2 (too bright, saturating) or 0.5 (too dark); both
 * GL_NORMALIZE and GL_RESCALE_NORMAL restore unit normals, so their columns
 * must match each other. Diffuse plus specular (shininess 12). */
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
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f};
    static const GLfloat dif[4] = {0.5f, 0.6f, 0.8f, 1.0f}, spec[4] = {0.45f, 0.45f, 0.4f, 1.0f};
    static const GLfloat scale[2] = {0.5f, 2.0f};
    int r, c;
    scene_begin(120, 80, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.0f);
    for (r = 0; r < 2; r++) {
        for (c = 0; c < 3; c++) {
            glViewport(40 * c, 40 * r, 40, 40);
            if (c == 1)
                glEnable(GL_NORMALIZE);
            else if (c == 2)
                glEnable(GL_RESCALE_NORMAL);
            glLoadIdentity();
            glScalef(scale[r], scale[r], scale[r]);
            sphere(0.9f / scale[r], 32, 16);
            glDisable(GL_NORMALIZE);
            glDisable(GL_RESCALE_NORMAL);
        }
    }
    return scene_end(argc, argv);
}
