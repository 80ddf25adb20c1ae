/* Every glDepthFunc on constant-depth quads. One column per function, in the
 * order NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS. The
 * left half of each column first gets a grey base quad at window depth 0.5;
 * the right half keeps the cleared depth 1.0. Then five horizontal bars at
 * window depths 0, 0.25, 0.5, 0.75 and 1.0 cross the column with the
 * function under test, so each bar passes or fails separately over the base
 * and over the cleared depth. */
#include "scene.h"

static void quad(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z); glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = {
        GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
        GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS
    };
    int c, r;
    scene_begin(106, 41, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (c = 0; c < 8; c++) {
        GLfloat x = 2.0f + 13.0f * (GLfloat)c;
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.4f, 0.4f, 0.4f);
        quad(x, 1.0f, x + 6.0f, 40.0f, 0.0f);
        glDepthFunc(funcs[c]);
        for (r = 0; r < 5; r++) {
            /* glOrtho(-1, 1) maps object z to window depth (1 - z) / 2 */
            GLfloat z = 1.0f - 0.5f * (GLfloat)r;
            GLfloat y = 3.0f + 7.5f * (GLfloat)r;
            glColor3f(r == 0 || r == 3 ? 1.0f : 0.0f, r == 1 || r == 3 ? 1.0f : 0.0f,
                      r >= 2 ? 1.0f : 0.0f);
            quad(x - 1.0f, y, x + 12.0f, y + 5.0f, z);
        }
    }
    return scene_end(argc, argv);
}
