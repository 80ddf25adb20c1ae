/* Distance attenuation of a positional light on a large plane of 32x32
 * quads, one 40x40 panel per setting: constant 2 (everything at half
 * strength), linear 1.5, quadratic 2, and all three together (0.3, 0.5,
 * 1.0). The light sits 0.8 above the plane, off centre, and has ambient,
 * diffuse and specular parts (shininess 5), all of which are attenuated;
 * the model ambient is 0. The factor is 1 / (kc + kl d + kq d^2), d the
 * distance from the vertex to the light in eye space. */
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
    static const GLfloat k[4][3] = {
        {2.0f, 0.0f, 0.0f}, {0.0f, 1.5f, 0.0f}, {0.0f, 0.0f, 2.0f}, {0.3f, 0.5f, 1.0f}
    };
    static const GLfloat zero[4] = {0, 0, 0, 1};
    static const GLfloat pos[4] = {-0.3f, 0.2f, 0.8f, 1.0f};
    static const GLfloat amb[4] = {0.2f, 0.15f, 0.1f, 1.0f};
    static const GLfloat ldif[4] = {0.85f, 0.8f, 0.7f, 1.0f};
    static const GLfloat mamb[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat mdif[4] = {0.85f, 0.75f, 0.6f, 1.0f};
    static const GLfloat mspec[4] = {0.35f, 0.4f, 0.6f, 1.0f};
    int p;
    scene_begin(160, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ldif);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspec);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    for (p = 0; p < 4; p++) {
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, k[p][0]);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, k[p][1]);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, k[p][2]);
        glViewport(40 * p, 0, 40, 40);
        plane(32);
    }
    return scene_end(argc, argv);
}
