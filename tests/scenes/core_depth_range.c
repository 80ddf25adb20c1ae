/* glDepthRange. Left third: with glDepthRange(0.2, 0.8) a triangle sloping
 * over the whole clip depth range gets window depths 0.2..0.8; then, back at
 * glDepthRange(0, 1), a constant quad at window depth 0.35 is drawn with
 * GL_LESS and shows where the triangle is farther than 0.35. Middle: the
 * reversed range glDepthRange(1, 0) makes the nearer of two crossing
 * triangles lose. Right: glDepthRange(-1, 2) is clamped to (0, 1). */
#include "scene.h"

static void crossing(GLfloat x0)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(x0 + 1.0f, 3.0f, 0.9f);
    glColor3f(1, 0.5f, 0); glVertex3f(x0 + 24.0f, 6.0f, -0.9f);
    glColor3f(1, 0, 0.5f); glVertex3f(x0 + 10.0f, 44.0f, 0.1f);
    glColor3f(0, 0, 1); glVertex3f(x0 + 24.0f, 40.0f, 0.8f);
    glColor3f(0, 1, 1); glVertex3f(x0 + 2.0f, 30.0f, -0.7f);
    glColor3f(0, 0.5f, 1); glVertex3f(x0 + 20.0f, 2.0f, -0.3f);
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(81, 47, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);

    glDepthRange(0.2, 0.8);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex3f(1.0f, 2.0f, 1.0f);
    glColor3f(0, 1, 0); glVertex3f(26.0f, 10.0f, -1.0f);
    glColor3f(1, 1, 1); glVertex3f(6.0f, 45.0f, -0.2f);
    glEnd();
    glDepthRange(0.0, 1.0);
    glColor3f(0.5f, 0.0f, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(0.0f, 12.0f, 0.3f); glVertex3f(27.0f, 12.0f, 0.3f);
    glVertex3f(27.0f, 36.0f, 0.3f); glVertex3f(0.0f, 36.0f, 0.3f);
    glEnd();

    glDepthRange(1.0, 0.0);
    crossing(27.0f);
    glDepthRange(-1.0, 2.0);
    crossing(54.0f);
    return scene_end(argc, argv);
}
