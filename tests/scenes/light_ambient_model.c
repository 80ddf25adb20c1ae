/* The light-model ambient term alone: lighting is on but no light is
 * enabled, so each sphere's colour is emission (black) + material ambient x
 * GL_LIGHT_MODEL_AMBIENT, a constant disc, with the alpha of the material
 * diffuse. Four spheres: the defaults (0.2 x 0.2 = 0.04); a coloured model
 * ambient set with glLightModelfv on a coloured material ambient; a model
 * ambient set with glLightModeliv (integers map to [-1, 1]) on a material
 * ambient set with glMaterialiv; and a model ambient above 1 with the
 * material set by GL_AMBIENT_AND_DIFFUSE, which must clamp per channel.
 * LIGHT1 is enabled but keeps its default black colours, so it adds
 * nothing. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, int slices, int stacks)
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
                glVertex3f(cx + 0.9f * n[0], 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat model1[4] = {1.0f, 0.5f, 0.25f, 1.0f};
    static const GLfloat amb1[4] = {0.8f, 0.62f, 1.0f, 0.3f};
    static const GLint model2[4] = {0x50000000, 0x7fffffff, 0x2a000000, 0x7fffffff};
    static const GLint amb2[4] = {0x7fffffff, 0x30000000, 0x60000000, 0x7fffffff};
    static const GLfloat model3[4] = {3.0f, 0.5f, 1.5f, 1.0f};
    static const GLfloat ad3[4] = {0.5f, 0.9f, 0.3f, 0.75f};
    scene_begin(128, 40, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 7.0, -1.25, 1.25, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.3f, 0.3f, 0.4f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT1);
    sphere(0.0f, 24, 12);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model1);
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb1);
    sphere(2.0f, 24, 12);
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, model2);
    glMaterialiv(GL_FRONT, GL_AMBIENT, amb2);
    sphere(4.0f, 24, 12);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model3);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ad3);
    sphere(6.0f, 24, 12);
    return scene_end(argc, argv);
}
