/* All eight lights at once (GL_MAX_LIGHTS = 8), each with its own colour,
 * on a sphere in front of a 32x24-quad back plane: six positional lights
 * (quadratic attenuation 0.5) on a circle around the sphere, one
 * directional light from below (its position given with glLightiv) and one
 * spotlight (cutoff and exponent given with glLighti) aimed at the plane's
 * upper right. Every light has a diffuse and a specular colour (sphere
 * shininess 40), so the sphere shows coloured highlights and the plane a
 * coloured pattern; sums clamp per channel. The model ambient is 0. */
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
    static const GLfloat col[8][4] = {
        {0.8f, 0.1f, 0.1f, 1}, {0.1f, 0.8f, 0.1f, 1}, {0.15f, 0.2f, 0.9f, 1}, {0.7f, 0.7f, 0.0f, 1},
        {0.0f, 0.6f, 0.7f, 1}, {0.7f, 0.0f, 0.6f, 1}, {0.4f, 0.3f, 0.2f, 1}, {0.6f, 0.6f, 0.6f, 1}
    };
    static const GLint below[4] = {0, -1, 0, 0};
    static const GLfloat spot_pos[4] = {0.4f, 0.2f, 1.2f, 1.0f}, spot_dir[3] = {1.0f, 1.0f, -1.5f};
    static const GLfloat zero[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    static const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1};
    int l;
    scene_begin(128, 96, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.5, 1.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    for (l = 0; l < 8; l++) {
        GLenum light = GL_LIGHT0 + (GLenum)l;
        glLightfv(light, GL_DIFFUSE, col[l]);
        glLightfv(light, GL_SPECULAR, col[l]);
        if (l < 6) {
            GLfloat pos[4];
            pos[0] = (GLfloat)(1.6 * cos(PI * l / 3.0 + 0.3));
            pos[1] = (GLfloat)(1.2 * sin(PI * l / 3.0 + 0.3));
            pos[2] = 0.4f;
            pos[3] = 1.0f;
            glLightfv(light, GL_POSITION, pos);
            glLightf(light, GL_QUADRATIC_ATTENUATION, 0.5f);
        }
        glEnable(light);
    }
    glLightiv(GL_LIGHT6, GL_POSITION, below);
    glLightfv(GL_LIGHT7, GL_POSITION, spot_pos);
    glLightfv(GL_LIGHT7, GL_SPOT_DIRECTION, spot_dir);
    glLighti(GL_LIGHT7, GL_SPOT_CUTOFF, 25);
    glLighti(GL_LIGHT7, GL_SPOT_EXPONENT, 2);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    sphere(0.9f, 48, 24);
    glMaterialfv(GL_FRONT, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glBegin(GL_QUADS);
    for (l = 0; l < 32 * 24; l++) {
        GLfloat x = -2.0f + 0.125f * (GLfloat)(l % 32), y = -1.5f + 0.125f * (GLfloat)(l / 32);
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex3f(x, y, -1.0f);
        glVertex3f(x + 0.125f, y, -1.0f);
        glVertex3f(x + 0.125f, y + 0.125f, -1.0f);
        glVertex3f(x, y + 0.125f, -1.0f);
    }
    glEnd();
    return scene_end(argc, argv);
}
