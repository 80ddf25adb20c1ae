/* Vertices at sub-pixel positions. Left: rectangles (two triangles each)
 * whose left and right edges sit k/256 of a pixel either side of a pixel
 * centre, k = -3..3, so the edge flips between including and excluding a
 * column exactly at the centre. Right: triangles with every coordinate a
 * multiple of 1/7 pixel, which do not fall on a 1/256 grid. */
#include "scene.h"

static void rect(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1);
    glVertex2f(x0, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

int main(int argc, char **argv)
{
    int k, i;
    scene_begin(64, 45, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    for (k = -3; k <= 3; k++) {
        GLfloat d = (GLfloat)k / 256.0f;
        GLfloat y = 2.0f + 6.0f * (GLfloat)(k + 3);
        glColor3f(1.0f, (GLfloat)(k + 3) / 6.0f, 0.0f);
        rect(3.5f + d, y + 0.5f + d, 12.5f + d, y + 4.5f + d);
        glColor3f(0.0f, (GLfloat)(k + 3) / 6.0f, 1.0f);
        rect(14.5f - d, y + 0.5f - d, 22.5f - d, y + 4.5f - d);
    }
    /* slanted edge through centres, offset by k/256 */
    for (k = -2; k <= 2; k++) {
        GLfloat d = (GLfloat)k / 256.0f;
        glColor3f(0.5f + 0.1f * (GLfloat)k, 1.0f, 0.5f);
        glBegin(GL_TRIANGLES);
        glVertex2f(24.5f + 3.0f * (GLfloat)(k + 2) + d, 2.5f);
        glVertex2f(26.5f + 3.0f * (GLfloat)(k + 2) + d, 42.5f);
        glVertex2f(24.5f + 3.0f * (GLfloat)(k + 2) + d, 42.5f);
        glEnd();
    }
    for (i = 0; i < 12; i++) {
        GLfloat x = 41.0f + (GLfloat)((i % 3) * 37) / 7.0f;
        GLfloat y = 1.0f + (GLfloat)((i / 3) * 75) / 7.0f;
        glColor3f((GLfloat)(i & 1), (GLfloat)((i >> 1) & 1), (GLfloat)((i >> 2) & 1) * 0.5f + 0.5f);
        glBegin(GL_TRIANGLES);
        glVertex2f(x + 1.0f / 7.0f, y + 3.0f / 7.0f);
        glVertex2f(x + 32.0f / 7.0f, y + 2.0f / 7.0f);
        glVertex2f(x + 13.0f / 7.0f, y + 60.0f / 7.0f);
        glEnd();
    }
    return scene_end(argc, argv);
}
