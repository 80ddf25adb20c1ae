/* A context with a 16-bit depth buffer (OSMesaCreateContextExt depthBits 16).
 * A base quad is drawn at window depth (32000 + 0.2) / 65535; bars slightly
 * farther (+0.1, +0.25 of a 16-bit step) then quantize to the same value and
 * pass GL_LEQUAL, fail GL_GREATER and pass GL_EQUAL, which a 24-bit buffer
 * would not do, while bars a whole step or more away compare as usual.
 * Crossing triangles with steep depth slopes check ordinary testing. */
#include "scene.h"

static void bar(GLdouble y, GLdouble h, GLdouble steps, GLenum func)
{
    /* object z for window depth (32000.2 + steps) / 65535 under glOrtho(-1,1) */
    GLdouble z = 1.0 - 2.0 * (32000.2 + steps) / 65535.0;
    glDepthFunc(func);
    glBegin(GL_QUADS);
    glVertex3d(2.0, y, z); glVertex3d(40.0, y, z);
    glVertex3d(40.0, y + h, z); glVertex3d(2.0, y + h, z);
    glEnd();
}

int main(int argc, char **argv)
{
    (void)scene_begin; /* only the _ext form is used here */
    scene_begin_ext(73, 43, OSMESA_RGBA, 16);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    bar(1.0, 37.0, 0.0, GL_ALWAYS);
    glColor3f(1, 0, 0); bar(2.0, 4.0, 0.1, GL_LEQUAL);
    glColor3f(0, 1, 0); bar(8.0, 4.0, 0.25, GL_EQUAL);
    glColor3f(0, 0, 1); bar(14.0, 4.0, 0.1, GL_GREATER);
    glColor3f(1, 1, 0); bar(20.0, 4.0, 1.0, GL_GREATER);
    glColor3f(0, 1, 1); bar(26.0, 4.0, 2.0, GL_LEQUAL);
    glColor3f(1, 0, 1); bar(32.0, 4.0, -1.0, GL_LESS);

    glDepthFunc(GL_LESS);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0); glVertex3f(44.0f, 2.0f, 0.9f);
    glColor3f(1, 1, 0.5f); glVertex3f(71.0f, 20.0f, -0.9f);
    glColor3f(1, 0.5f, 0.5f); glVertex3f(48.0f, 41.0f, 0.5f);
    glColor3f(0, 0.5f, 1); glVertex3f(70.0f, 40.0f, 0.8f);
    glColor3f(0.5f, 0.5f, 1); glVertex3f(45.0f, 22.0f, -0.95f);
    glColor3f(0, 1, 0.5f); glVertex3f(66.0f, 1.0f, 0.2f);
    glEnd();
    return scene_end(argc, argv);
}
