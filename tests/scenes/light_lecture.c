/* A lecture-style lit scene at 128x128: two spheres, a capped cylinder and a
 * cone standing on a tessellated floor, in perspective (glFrustum), depth
 * test on, back faces culled. Two lights: a warm positional key light with
 * a little linear attenuation and a cool directional fill light. The
 * objects' colours come from glColor through glColorMaterial(GL_FRONT,
 * GL_AMBIENT_AND_DIFFUSE); all share a white specular (shininess 40) except
 * the floor, which has none. Smooth shading, analytic normals throughout
 * (the cone's slant normals, flat normals on the caps). */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

/* Surface of revolution about y, 32 sides: radius r0 at height y0 with the
 * profile normal (n0x, n0y), up to radius r1 at y1 with (n1x, n1y). */
static void band(double r0, double y0, double n0x, double n0y,
                 double r1, double y1, double n1x, double n1y)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 32; i++) {
        double b = 2.0 * PI * i / 32;
        glNormal3f((GLfloat)(n1x * sin(b)), (GLfloat)n1y, (GLfloat)(n1x * cos(b)));
        glVertex3f((GLfloat)(r1 * sin(b)), (GLfloat)y1, (GLfloat)(r1 * cos(b)));
        glNormal3f((GLfloat)(n0x * sin(b)), (GLfloat)n0y, (GLfloat)(n0x * cos(b)));
        glVertex3f((GLfloat)(r0 * sin(b)), (GLfloat)y0, (GLfloat)(r0 * cos(b)));
    }
    glEnd();
}

static void sphere(double r)
{
    int j;
    for (j = 0; j < 16; j++) {
        double a0 = PI * (j / 16.0 - 0.5), a1 = PI * ((j + 1) / 16.0 - 0.5);
        band(r * cos(a0), r * sin(a0), cos(a0), sin(a0), r * cos(a1), r * sin(a1), cos(a1), sin(a1));
    }
}

int main(int argc, char **argv)
{
    static const GLfloat key[4] = {-2.0f, 4.0f, 3.0f, 1.0f}, fill[4] = {1.0f, 0.5f, 0.6f, 0.0f};
    static const GLfloat warm[4] = {1.0f, 0.92f, 0.8f, 1}, cool[4] = {0.2f, 0.25f, 0.4f, 1};
    static const GLfloat white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
    int i, j;
    scene_begin(128, 128, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.6f, -7.0f);
    glRotatef(22.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, key);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);
    glLightfv(GL_LIGHT1, GL_POSITION, fill);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    glColor3f(0.35f, 0.55f, 0.3f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < 12; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 12; i++) {
            glVertex3f(-3.0f + 0.5f * (GLfloat)i, 0.0f, -3.0f + 0.5f * (GLfloat)j);
            glVertex3f(-3.0f + 0.5f * (GLfloat)i, 0.0f, -2.5f + 0.5f * (GLfloat)j);
        }
        glEnd();
    }
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(-1.2f, 0.8f, 0.6f);
    glColor3f(0.85f, 0.2f, 0.15f);
    sphere(0.8);
    glTranslatef(2.3f, -0.35f, 0.9f);
    glColor3f(0.9f, 0.85f, 0.8f);
    sphere(0.45);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.0f, -1.2f);
    glColor3f(0.2f, 0.35f, 0.85f);
    band(0.5, 0.0, 1.0, 0.0, 0.5, 1.6, 1.0, 0.0);
    band(0.5, 1.6, 0.0, 1.0, 0.0, 1.6, 0.0, 1.0);
    glTranslatef(-2.4f, 0.0f, -1.3f);
    glColor3f(0.9f, 0.75f, 0.15f);
    band(0.6, 0.0, 1.5 / sqrt(2.61), 0.6 / sqrt(2.61), 0.0, 1.5, 1.5 / sqrt(2.61), 0.6 / sqrt(2.61));
    glPopMatrix();
    return scene_end(argc, argv);
}
