/* Point sizes 1, 1.5, 2, 3, 4 and 6 (one row each, bottom to top), every size
 * drawn at eight fractional positions that step the centre through a pixel in
 * eighths along x and in sevenths along y. Which pixel centres fall inside
 * each square depends on the exact size and position (half-integer sizes and
 * centres on pixel boundaries are the delicate cases). */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLfloat sizes[6] = {1.0f, 1.5f, 2.0f, 3.0f, 4.0f, 6.0f};
    int r, i;
    scene_begin(97, 67, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    for (r = 0; r < 6; r++) {
        glPointSize(sizes[r]);
        glBegin(GL_POINTS);
        for (i = 0; i < 8; i++) {
            glColor3f(r & 1 ? 1.0f : 0.4f, (GLfloat)i / 7.0f, r & 2 ? 1.0f : 0.3f);
            glVertex2f(6.0f + 12.0f * (GLfloat)i + (GLfloat)i / 8.0f,
                       4.0f + 11.0f * (GLfloat)r + (GLfloat)i / 7.0f);
        }
        glEnd();
    }
    return scene_end(argc, argv);
}
