/* Wide lines: five stars of 16 lines each, radiating in all directions from a
 * centre at a sub-pixel position, with glLineWidth 1, 2, 3, 5 and 7.5. Each
 * spoke has its own flat colour, so the shape of wide line ends and the
 * x-major/y-major switch at 45 degrees show, as do overlaps near the centre
 * (later spokes win). Width 7.5 is not an integer. */
#include "scene.h"
#include <math.h>

static void star(GLfloat cx, GLfloat cy, GLfloat r, GLfloat width)
{
    int i;
    glLineWidth(width);
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        double a = (double)i * 3.14159265358979 / 8.0 + 0.05;
        glColor3f((GLfloat)(i & 1), (GLfloat)((i >> 1) & 1), (i & 4) ? 1.0f : 0.3f);
        glVertex2f(cx + 0.2f * r * (GLfloat)cos(a), cy + 0.2f * r * (GLfloat)sin(a));
        glVertex2f(cx + r * (GLfloat)cos(a), cy + r * (GLfloat)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(151, 97, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    star(24.3f, 24.6f, 21.0f, 1.0f);
    star(74.5f, 24.5f, 21.0f, 2.0f);
    star(125.1f, 25.0f, 22.0f, 3.0f);
    star(37.7f, 71.2f, 23.0f, 5.0f);
    star(107.0f, 71.0f, 24.0f, 7.5f);
    return scene_end(argc, argv);
}
