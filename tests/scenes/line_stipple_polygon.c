/* Line stipple on polygons drawn as outlines (glPolygonMode GL_LINE): the edges of a
 * quad and a fan, stippled. A known difference from Mesa (tests/mesa/known_differences.txt):
 * the pattern's phase on some edges is off by one pixel. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(64, 48, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    glTranslatef(-90.0f, -48.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x5555);
    glColor3f(0.6f, 0.8f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2f(96, 50); glVertex2f(124, 52); glVertex2f(122, 70); glVertex2f(98, 68);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(110, 80); glVertex2f(126, 76); glVertex2f(124, 94); glVertex2f(100, 92);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return scene_end(argc, argv);
}
