/* Many small triangles sharing edges: a tessellated disc made of a
 * GL_TRIANGLE_FAN of 96 thin triangles around an off-grid centre, surrounded
 * by a GL_TRIANGLE_STRIP ring of 192 triangles, all smooth coloured by angle
 * and radius. Every interior edge is shared, so a fill-rule gap or a double
 * hit changes pixels along the spokes, and long thin triangles near the
 * centre test interpolation setup. */
#include "scene.h"
#include <math.h>

static void colour(int i, GLfloat r)
{
    double a = (double)i * 6.283185307179586 / 96.0;
    glColor3f(0.5f + 0.5f * (GLfloat)cos(a) * r, 0.5f + 0.5f * (GLfloat)sin(a) * r, 1.0f - r * 0.8f);
}

static void vertex(GLfloat cx, GLfloat cy, int i, GLfloat r)
{
    double a = (double)i * 6.283185307179586 / 96.0;
    glVertex2f(cx + r * (GLfloat)cos(a), cy + r * (GLfloat)sin(a));
}

int main(int argc, char **argv)
{
    int i;
    const GLfloat cx = 50.37f, cy = 45.61f;
    scene_begin(101, 91, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);

    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(cx, cy);
    for (i = 0; i <= 96; i++) {
        colour(i, 0.6f);
        vertex(cx, cy, i % 96, 26.0f);
    }
    glEnd();

    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 96; i++) {
        colour(i, 0.6f);
        vertex(cx, cy, i % 96, 26.0f);
        colour(i + 48, 1.0f);
        vertex(cx, cy, i % 96, 44.0f);
    }
    glEnd();
    return scene_end(argc, argv);
}
