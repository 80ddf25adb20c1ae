/* A finely tessellated lit sphere in one glBegin(GL_TRIANGLES): 160 slices x 80
 * stacks, 76,800 vertices, at 128x128, so most triangles are smaller than a pixel
 * and many cover no pixel centre at all. It is one batch large enough to be shaded
 * and rasterized on several threads (the test also draws it on one). Two lights,
 * specular, the depth test; back faces are drawn and lose the depth test. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846
#define SLICES 160
#define STACKS 80

static void vertex(int i, int j)
{
    double a = PI * ((double)j / STACKS - 0.5), b = 2.0 * PI * i / SLICES;
    GLfloat n[3];
    n[0] = (GLfloat)(cos(a) * sin(b));
    n[1] = (GLfloat)sin(a);
    n[2] = (GLfloat)(cos(a) * cos(b));
    glNormal3fv(n);
    glVertex3fv(n);
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.5f, 0.6f, 1.0f, 0.0f};
    static const GLfloat pos[4] = {1.5f, -1.0f, 2.0f, 1.0f};
    static const GLfloat warm[4] = {0.9f, 0.6f, 0.4f, 1.0f};
    static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    static const GLfloat mdif[4] = {0.5f, 0.7f, 0.9f, 1.0f};
    int i, j;
    scene_begin(128, 128, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.3f, 0.0f);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_POSITION, pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_SPECULAR, spec);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glBegin(GL_TRIANGLES);
    for (j = 0; j < STACKS; j++)
        for (i = 0; i < SLICES; i++) {
            vertex(i, j);
            vertex(i + 1, j);
            vertex(i + 1, j + 1);
            vertex(i, j);
            vertex(i + 1, j + 1);
            vertex(i, j + 1);
        }
    glEnd();
    return scene_end(argc, argv);
}
