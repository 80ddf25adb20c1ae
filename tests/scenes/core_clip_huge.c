/* A big triangle whose vertices lie about 1e4 pixels outside the window
 * (pixel-exact ortho), smooth coloured, so only a small, nearly linear slice
 * of its colour ramp is visible and the edges crossing the window come from
 * clipping (or guard-band) arithmetic on large coordinates. A second huge
 * triangle has one edge crossing the window diagonally. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(61, 43, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-9000.0f, -7000.0f);
    glColor3f(0, 1, 0); glVertex2f(12000.0f, -6500.0f);
    glColor3f(0, 0, 1); glVertex2f(30.5f, 10021.25f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(-9995.3f, -7498.1f);
    glColor3f(1, 1, 0); glVertex2f(10005.2f, 7502.3f);
    glColor3f(0, 1, 1); glVertex2f(-10000.0f, 10000.0f);
    glEnd();
    return scene_end(argc, argv);
}
