/* GL_LIGHT_MODEL_COLOR_CONTROL: GL_SINGLE_COLOR (left column) against
 * GL_SEPARATE_SPECULAR_COLOR (right column). With a separate specular
 * colour the specular sum is clamped on its own, interpolated as the
 * secondary colour and added per fragment; with a single colour everything
 * is summed and clamped per vertex. Bottom row: a negative emission of -0.5
 * pulls the primary colour below 0, so the single-colour highlight is
 * dimmed by it and the separate one is not. Top row: a bright light
 * saturates the primary colour over much of the sphere while a blue
 * specular highlight sits on top, so the per-vertex and per-fragment sums
 * interpolate differently. Spheres of 32 x 16 quads, shininess 20. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

static void sphere(GLfloat cx, GLfloat cy, int slices, int stacks)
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
                glVertex3f(cx + 0.9f * n[0], cy + 0.9f * n[1], 0.9f * n[2]);
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.5f, 0.5f, 1.0f, 0.0f};
    static const GLfloat em_neg[4] = {-0.5f, -0.5f, -0.5f, 1.0f}, em_zero[4] = {0, 0, 0, 1};
    static const GLfloat dif1[4] = {0.6f, 0.55f, 0.4f, 1.0f}, spec1[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat dif2[4] = {0.95f, 0.7f, 0.3f, 1.0f}, spec2[4] = {0.2f, 0.45f, 1.0f, 1.0f};
    static const GLfloat bright[4] = {1.6f, 1.6f, 1.6f, 1.0f};
    int c;
    scene_begin(80, 80, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 3.0, -1.0, 3.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    for (c = 0; c < 2; c++) {
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, c ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, spec1);
        glMaterialfv(GL_FRONT, GL_EMISSION, em_neg);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif1);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec1);
        sphere(2.0f * (GLfloat)c, 0.0f, 32, 16);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, bright);
        glMaterialfv(GL_FRONT, GL_EMISSION, em_zero);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif2);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec2);
        sphere(2.0f * (GLfloat)c, 2.0f, 32, 16);
    }
    return scene_end(argc, argv);
}
