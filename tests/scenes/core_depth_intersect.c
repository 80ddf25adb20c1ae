/* GL_DEPTH_TEST with GL_LESS on interpenetrating triangles: three smooth
 * coloured triangles with sloped depth pierce each other pairwise (the
 * classic interlocking triple), so each one is in front over part of its area
 * and behind elsewhere. A fourth triangle is pierced by a constant-depth quad
 * drawn first. The visible boundaries are the depth-crossing lines. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(79, 63, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_QUADS);
    glColor3f(0.6f, 0.6f, 0.6f);
    glVertex3f(50.0f, 4.0f, 0.1f); glVertex3f(77.0f, 4.0f, 0.1f);
    glVertex3f(77.0f, 30.0f, 0.1f); glVertex3f(50.0f, 30.0f, 0.1f);
    glEnd();

    glBegin(GL_TRIANGLES);
    /* red: near at the bottom left, far at the right */
    glColor3f(1, 0, 0);    glVertex3f(3.0f, 5.0f, 0.9f);
    glColor3f(1, 0.6f, 0); glVertex3f(45.0f, 12.0f, -0.8f);
    glColor3f(1, 0, 0.4f); glVertex3f(20.0f, 55.0f, 0.3f);
    /* green */
    glColor3f(0, 1, 0);    glVertex3f(40.0f, 3.0f, 0.5f);
    glColor3f(0.6f, 1, 0); glVertex3f(30.0f, 58.0f, -0.7f);
    glColor3f(0, 1, 0.5f); glVertex3f(2.0f, 30.0f, -0.2f);
    /* blue */
    glColor3f(0, 0, 1);    glVertex3f(44.0f, 50.0f, 0.85f);
    glColor3f(0, 0.5f, 1); glVertex3f(5.0f, 48.0f, -0.6f);
    glColor3f(0.5f, 0, 1); glVertex3f(25.0f, 1.0f, -0.4f);
    /* yellow through the grey quad */
    glColor3f(1, 1, 0);    glVertex3f(52.0f, 10.0f, 0.7f);
    glColor3f(1, 1, 0.5f); glVertex3f(76.0f, 20.0f, -0.6f);
    glColor3f(0.7f, 0.7f, 0); glVertex3f(58.0f, 60.0f, 0.4f);
    glEnd();
    return scene_end(argc, argv);
}
