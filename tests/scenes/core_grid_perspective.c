/* Perspective-correct colour interpolation: a floor grid of 10 x 10 smooth
 * quads (drawn as GL_QUAD_STRIP rows) receding from z = -1.2 to z = -14 under
 * glFrustum, with vertex colours alternating so every cell has a strong
 * gradient, and a single big wall quad from near to far whose colour ramps
 * from red at the near edge to blue at the far edge; with perspective
 * correction the ramp is compressed towards the far end. Depth test on. */
#include "scene.h"

int main(int argc, char **argv)
{
    int i, j;
    scene_begin(120, 90, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    for (j = 0; j < 10; j++) {
        GLfloat z0 = -1.2f - 1.28f * (GLfloat)j, z1 = z0 - 1.28f;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 10; i++) {
            GLfloat x = -3.0f + 0.6f * (GLfloat)i;
            GLfloat c = (GLfloat)((i + j) & 1);
            glColor3f(c, 1.0f - c, 0.2f + 0.06f * (GLfloat)j);
            glVertex3f(x, -1.0f, z0);
            glColor3f(1.0f - c, c * 0.5f, 0.26f + 0.06f * (GLfloat)j);
            glVertex3f(x, -1.0f, z1);
        }
        glEnd();
    }

    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex3f(1.3f, -1.0f, -1.5f);
    glColor3f(0, 0, 1); glVertex3f(1.3f, -1.0f, -25.0f);
    glColor3f(0, 0, 1); glVertex3f(1.3f, 3.0f, -25.0f);
    glColor3f(1, 1, 0); glVertex3f(1.3f, 3.0f, -1.5f);
    glEnd();
    return scene_end(argc, argv);
}
