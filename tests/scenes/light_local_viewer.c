/* GL_LIGHT_MODEL_LOCAL_VIEWER off (left, set with glLightModelf 0) and on
 * (right, glLightModeli GL_TRUE) under the same perspective view: a sphere
 * on a 32x32-quad floor, one directional light from behind with a strong
 * specular part and a diffuse-only fill light from the front. With an
 * infinite viewer the half vector is the same everywhere, so the floor's
 * highlight is broad and even; with a local viewer it uses the direction
 * to the eye at each vertex and the highlights move and tighten. Floor
 * shininess 30, sphere 60; depth test on. */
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
    static const GLfloat dir[4] = {0.15f, 0.77f, -0.62f, 0.0f};
    static const GLfloat fill[4] = {-0.5f, 0.3f, 1.0f, 0.0f}, grey[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat floor_dif[4] = {0.25f, 0.35f, 0.25f, 1.0f};
    static const GLfloat ball_dif[4] = {0.7f, 0.2f, 0.15f, 1.0f};
    int p, i, j;
    scene_begin(128, 64, OSMESA_RGBA);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, grey);
    glEnable(GL_LIGHT1);
    glTranslatef(0.0f, -0.1f, -3.2f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    for (p = 0; p < 2; p++) {
        glViewport(64 * p, 0, 64, 64);
        if (p == 0)
            glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
        else
            glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, ball_dif);
        glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
        sphere(0.6f, 40, 20);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, floor_dif);
        glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
        glNormal3f(0.0f, 1.0f, 0.0f);
        for (j = 0; j < 32; j++) {
            glBegin(GL_QUAD_STRIP);
            for (i = 0; i <= 32; i++) {
                GLfloat x = -2.0f + 0.125f * (GLfloat)i;
                glVertex3f(x, -0.6f, 2.0f - 0.125f * (GLfloat)j);
                glVertex3f(x, -0.6f, 2.0f - 0.125f * (GLfloat)(j + 1));
            }
            glEnd();
        }
    }
    return scene_end(argc, argv);
}
