/* The face argument of glColorMaterial under two-sided lighting, on the
 * open tilted cylinder of light_two_side_cylinder (outside = front faces,
 * inside = back faces). Each panel sets one glColor before drawing (outside
 * glBegin/glEnd). Panels: glColorMaterial(GL_FRONT, GL_DIFFUSE) with
 * magenta, so only the outside turns magenta and the inside keeps its
 * plain blue-grey back material; glColorMaterial(GL_BACK, GL_DIFFUSE) with
 * green, the reverse (outside grey); glColorMaterial(GL_FRONT_AND_BACK,
 * GL_AMBIENT_AND_DIFFUSE) with orange, both sides. The materials are reset
 * between panels. (A colour given per vertex inside glBegin/glEnd is not
 * used here: Mesa 22.3.6 then computes a tracked back material's light
 * products in the red channel only and leaves green and blue undefined, a
 * writemask bug in ffvertex_prog.c.) */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void cylinder(int sides)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= sides; i++) {
        double b = 2.0 * PI * i / sides;
        GLfloat x = (GLfloat)sin(b), z = (GLfloat)cos(b);
        glNormal3f(x, 0.0f, z);
        glVertex3f(0.8f * x, 0.8f, 0.8f * z);
        glVertex3f(0.8f * x, -0.8f, 0.8f * z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum face[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLenum mode[3] = {GL_DIFFUSE, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE};
    static const GLfloat col[3][3] = {{0.85f, 0.2f, 0.75f}, {0.3f, 0.85f, 0.25f}, {0.95f, 0.6f, 0.15f}};
    static const GLfloat dir[4] = {-0.4f, 0.8f, 0.6f, 0.0f};
    static const GLfloat front_dif[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const GLfloat back_dif[4] = {0.35f, 0.35f, 0.6f, 1.0f};
    static const GLfloat amb[4] = {0.2f, 0.2f, 0.2f, 1.0f}, lamb[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    int p;
    scene_begin(144, 72, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.8, 1.8, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    for (p = 0; p < 3; p++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, front_dif);
        glMaterialfv(GL_BACK, GL_DIFFUSE, back_dif);
        glColorMaterial(face[p], mode[p]);
        glEnable(GL_COLOR_MATERIAL);
        glColor3fv(col[p]);
        glViewport(48 * p, 0, 48, 72);
        cylinder(48);
        glDisable(GL_COLOR_MATERIAL);
    }
    return scene_end(argc, argv);
}
