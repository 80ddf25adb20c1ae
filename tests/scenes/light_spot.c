/* A spotlight with cutoff 45, exponent 4 and the unnormalized direction
 * (2, 1, -4) on a finely tessellated plane (64 x 48 quads, a vertex every 2
 * pixels): the light sits 0.7 above the plane, off to the lower left, and
 * aims down and to the upper right, so the lit region is an elongated
 * ellipse with a soft (exponent) falloff inside and a hard edge at the
 * cutoff. Diffuse plus a weak specular (shininess 30); the model ambient
 * 0.2 x material ambient shows outside the cone. */
#include "scene.h"

static void plane(GLfloat w, GLfloat h, int nx, int ny)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < ny; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= nx; i++) {
            GLfloat x = -w + 2.0f * w * (GLfloat)i / (GLfloat)nx;
            glVertex3f(x, -h + 2.0f * h * (GLfloat)(j + 1) / (GLfloat)ny, 0.0f);
            glVertex3f(x, -h + 2.0f * h * (GLfloat)j / (GLfloat)ny, 0.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat pos[4] = {-1.3f, -0.8f, 0.7f, 1.0f};
    static const GLfloat dir[3] = {2.0f, 1.0f, -4.0f};
    static const GLfloat ldif[4] = {1.0f, 0.95f, 0.85f, 1.0f};
    static const GLfloat mdif[4] = {0.75f, 0.8f, 0.85f, 1.0f};
    static const GLfloat mspec[4] = {0.35f, 0.35f, 0.35f, 1.0f};
    scene_begin(128, 96, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, ldif);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    plane(2.0f, 1.5f, 64, 48);
    return scene_end(argc, argv);
}
