/* GL_TRIANGLE_FAN around a centre vertex with seven rim vertices (six
 * triangles), smooth on the left and flat on the right. With flat shading
 * triangle i takes the colour of rim vertex i+2 (the last vertex of each
 * triangle), never the centre's colour. The fan is not convex as a whole
 * (one rim vertex dips in), which changes winding for one triangle. */
#include "scene.h"

static const GLfloat pal[8][3] = {
    {1, 1, 1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
    {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, 0.5f, 0}
};
static const GLfloat rim[7][2] = {
    {15.0f, 0.0f}, {10.0f, 12.0f}, {-3.0f, 15.5f}, {-14.0f, 6.0f},
    {-2.0f, -2.5f}, {-12.0f, -13.0f}, {6.0f, -15.0f}
};

static void fan(GLfloat cx, GLfloat cy)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glColor3fv(pal[0]);
    glVertex2f(cx, cy);
    for (i = 0; i < 7; i++) {
        glColor3fv(pal[i + 1]);
        glVertex2f(cx + rim[i][0], cy + rim[i][1]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(70, 36, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    fan(17.3f, 17.6f);
    glShadeModel(GL_FLAT);
    fan(52.1f, 18.2f);
    return scene_end(argc, argv);
}
