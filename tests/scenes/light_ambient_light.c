/* The ambient term of lights, alone. The material has only an ambient colour
 * (diffuse, specular and emission black) and the model ambient is 0, so
 * every pixel is material ambient x light ambient x attenuation x spot. Three
 * 48x48 panels, each a 16x16-quad plane facing the viewer: (1) two
 * directional lights whose ambient colours add up to a constant colour;
 * (2) a positional light with constant, linear and quadratic attenuation,
 * which must fade the ambient term with distance; (3) a spotlight (cutoff 30,
 * exponent 2), whose ambient contribution exists only inside the cone. */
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
    static const GLfloat black[4] = {0, 0, 0, 1}, zero[4] = {0, 0, 0, 0};
    static const GLfloat mat_amb[4] = {1.0f, 0.8f, 0.5f, 1.0f};
    static const GLfloat amb0[4] = {0.62f, 0.5f, 0.9f, 1.0f}, amb1[4] = {0.3f, 0.4f, 0.0f, 1.0f};
    static const GLfloat dir1[4] = {1.0f, 1.0f, 1.0f, 0.0f};
    static const GLfloat pos2[4] = {-0.5f, 0.5f, 0.5f, 1.0f}, pos3[4] = {0.3f, -0.2f, 1.5f, 1.0f};
    static const GLfloat down[3] = {0.0f, 0.0f, -1.0f};
    scene_begin(144, 48, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb0);
    glLightfv(GL_LIGHT1, GL_AMBIENT, amb1);
    glLightfv(GL_LIGHT1, GL_POSITION, dir1);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    glViewport(0, 0, 48, 48);
    plane(16);

    glDisable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, pos2);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f);
    glViewport(48, 0, 48, 48);
    plane(16);

    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos3);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glViewport(96, 0, 48, 48);
    plane(16);
    return scene_end(argc, argv);
}
