/* Fill rule on edges that pass exactly through pixel centres, and on edges
 * shared by adjacent triangles. Left: a fan of eight triangles around a pixel
 * centre with rim vertices on pixel centres (horizontal, vertical and 45-degree
 * edges through centres), alternating colours so the owner of every shared
 * edge pixel shows. Right: a mesh of triangles with vertices on pixel centres
 * and on pixel corners; a gap shows the grey background, and a pixel drawn by
 * two triangles shows the colour of the later one. */
#include "scene.h"

static const GLfloat pal[4][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}
};

static void gv(int i, int j, GLfloat *v)
{
    v[0] = 28.0f + 3.0f * (GLfloat)i + ((j & 1) ? 0.5f : 0.0f);
    v[1] = 1.5f + 4.0f * (GLfloat)j + ((i & 1) ? 0.5f : 0.0f);
}

int main(int argc, char **argv)
{
    static const GLfloat rim[9][2] = {
        {10, 0}, {10, 10}, {0, 10}, {-10, 10}, {-10, 0},
        {-10, -10}, {0, -10}, {10, -10}, {10, 0}
    };
    int i, j;
    scene_begin(61, 29, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    for (i = 0; i < 8; i++) {
        glBegin(GL_TRIANGLES);
        glColor3fv(pal[i & 3]);
        glVertex2f(13.5f, 14.5f);
        glVertex2f(13.5f + rim[i][0], 14.5f + rim[i][1]);
        glVertex2f(13.5f + rim[i + 1][0], 14.5f + rim[i + 1][1]);
        glEnd();
    }

    /* mesh on a shared vertex grid; odd rows shift half a pixel in x and odd
     * columns half a pixel in y, so edges run through centres and corners */
    for (j = 0; j < 6; j++) {
        for (i = 0; i < 10; i++) {
            GLfloat a[2], b[2], c[2], d[2];
            gv(i, j, a); gv(i + 1, j, b); gv(i + 1, j + 1, c); gv(i, j + 1, d);
            glBegin(GL_TRIANGLES);
            glColor3fv(pal[(i + 2 * j) & 3]);
            glVertex2fv(a); glVertex2fv(b); glVertex2fv(c);
            glColor3fv(pal[(i + 2 * j + 1) & 3]);
            glVertex2fv(a); glVertex2fv(c); glVertex2fv(d);
            glEnd();
        }
    }
    return scene_end(argc, argv);
}
