/* Polygon offset of degenerate triangles in the unfilled modes: Mesa's draw module
 * divides by the zero determinant, so a triangle with two equal vertices gets a NaN
 * offset and one with three distinct collinear vertices an infinite one, which moves
 * its edges to the near or far end of the depth range. Each row draws such triangles
 * (and a normal one) as lines or points with glPolygonOffset, behind and in front of a
 * filled depth-tested quad. The last row culls back faces with glFrontFace(GL_CW): Mesa
 * takes a zero-area triangle as back-facing for culling whatever the winding. */
#include "scene.h"

static void triangles(float y, float z)
{
    glBegin(GL_TRIANGLES);
    /* two equal vertices */
    glVertex3f(4, y, z); glVertex3f(4, y, z); glVertex3f(20, y + 10, z);
    /* collinear, distinct */
    glVertex3f(24, y, z); glVertex3f(32, y + 5, z); glVertex3f(40, y + 10, z);
    /* collinear with a slope in depth */
    glVertex3f(44, y, z - 0.2f); glVertex3f(52, y + 5, z); glVertex3f(60, y + 10, z + 0.2f);
    /* an ordinary triangle */
    glVertex3f(64, y, z); glVertex3f(80, y, z + 0.3f); glVertex3f(72, y + 10, z - 0.3f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLfloat offsets[4][2] = {{-1, -1}, {1, 1}, {-2, 0}, {0, -4}};
    int row;
    scene_begin(84, 80, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3f, 0.3f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0); glVertex3f(84, 0, 0); glVertex3f(84, 80, 0); glVertex3f(0, 80, 0);
    glEnd();
    for (row = 0; row < 4; row++) {
        glPolygonOffset(offsets[row][0], offsets[row][1]);
        glEnable(row < 2 ? GL_POLYGON_OFFSET_LINE : GL_POLYGON_OFFSET_POINT);
        glPolygonMode(GL_FRONT_AND_BACK, row < 2 ? GL_LINE : GL_POINT);
        glPointSize(2.0f);
        glColor3f(1.0f, row & 1 ? 1.0f : 0.4f, 0.2f);
        /* behind the quad (farther: ortho z is negated) and in front of it */
        triangles(2.0f + 16.0f * (float)row, 0.5f);
        glColor3f(0.2f, 1.0f, row & 1 ? 1.0f : 0.4f);
        triangles(8.0f + 16.0f * (float)row, -0.5f);
        glDisable(GL_POLYGON_OFFSET_LINE);
        glDisable(GL_POLYGON_OFFSET_POINT);
    }
    glFrontFace(GL_CW);
    glEnable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1, -1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0f, 1.0f, 1.0f);
    triangles(66.0f, 0.5f);
    return scene_end(argc, argv);
}
