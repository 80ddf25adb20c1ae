/* Non-unit normals given with glNormal3f, identity or uniformly scaled
 * modelview. Columns: normals of length 0.25, 0.5, 1, 2 and 4 (the unit
 * sphere normal times that factor). Rows, bottom to top: no normalization
 * (diffuse and specular scale with the length, saturating or fading);
 * GL_NORMALIZE (all five equal to the unit column); GL_RESCALE_NORMAL under
 * a modelview scale of 2 with the object radius halved (the rescale only
 * undoes the modelview's scale, so this row must equal the bottom row).
 * Diffuse plus specular (shininess 8); the light has an ambient part. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat r, GLfloat len, int slices, int stacks)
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
                glNormal3f(len * n[0], len * n[1], len * n[2]);
                glVertex3f(r * n[0], r * n[1], r * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.4f, 0.5f, 1.0f, 0.0f}, lamb[4] = {0.15f, 0.15f, 0.15f, 1};
    static const GLfloat dif[4] = {0.7f, 0.55f, 0.35f, 1.0f}, spec[4] = {0.3f, 0.3f, 0.35f, 1.0f};
    static const GLfloat len[5] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
    int r, c;
    scene_begin(150, 90, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    for (r = 0; r < 3; r++) {
        glLoadIdentity();
        if (r == 1)
            glEnable(GL_NORMALIZE);
        if (r == 2) {
            glEnable(GL_RESCALE_NORMAL);
            glScalef(2.0f, 2.0f, 2.0f);
        }
        for (c = 0; c < 5; c++) {
            glViewport(30 * c, 30 * r, 30, 30);
            sphere(r == 2 ? 0.45f : 0.9f, len[c], 24, 12);
        }
        glDisable(GL_NORMALIZE);
        glDisable(GL_RESCALE_NORMAL);
    }
    return scene_end(argc, argv);
}
