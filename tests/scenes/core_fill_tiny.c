/* Tiny triangles, from a tenth of a pixel to about two pixels across, placed
 * at sub-pixel offsets that walk through the pixel in sevenths and fifths. Many
 * cover no pixel centre and must vanish, others light exactly one or two
 * pixels; each is a different colour so a misplaced pixel shows. */
#include "scene.h"

int main(int argc, char **argv)
{
    int i, j;
    scene_begin(53, 43, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    for (j = 0; j < 10; j++) {
        for (i = 0; i < 12; i++) {
            GLfloat s = 0.1f + 0.17f * (GLfloat)((i + 3 * j) % 12);
            GLfloat x = 1.0f + 4.3f * (GLfloat)i + (GLfloat)(j % 7) / 7.0f;
            GLfloat y = 1.0f + 4.1f * (GLfloat)j + (GLfloat)(i % 5) / 5.0f;
            glColor3f((GLfloat)(i % 4) / 3.0f, (GLfloat)(j % 3) / 2.0f, 1.0f - (GLfloat)(i % 2) * 0.5f);
            if ((i + j) & 1) {
                glVertex2f(x, y); glVertex2f(x + s, y); glVertex2f(x, y + s);
            } else {
                glVertex2f(x + s, y + s); glVertex2f(x, y + s * 0.5f); glVertex2f(x + s * 0.5f, y);
            }
        }
    }
    glEnd();
    return scene_end(argc, argv);
}
