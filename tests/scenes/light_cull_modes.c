/* Every glCullFace mode with both glFrontFace windings. Columns: culling
 * off, GL_FRONT, GL_BACK, GL_FRONT_AND_BACK (which draws no polygon at
 * all). Rows: glFrontFace(GL_CCW) (bottom) and GL_CW (top). Each cell holds
 * a counter-clockwise triangle (lower left), a clockwise triangle (lower
 * right), a counter-clockwise quad (upper left) and a clockwise quad (upper
 * right), all with normal +z. Two-sided lighting with a light in front
 * (+z) and one behind (-z) colours survivors by facing: front faces get
 * the orange front material, back faces the blue back material. */
#include "scene.h"

static void cell(GLfloat x, GLfloat y)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(x + 2, y + 2); glVertex2f(x + 14, y + 2); glVertex2f(x + 8, y + 14);
    glVertex2f(x + 18, y + 2); glVertex2f(x + 24, y + 14); glVertex2f(x + 30, y + 2);
    glEnd();
    glBegin(GL_QUADS);
    glVertex2f(x + 2, y + 17); glVertex2f(x + 14, y + 17);
    glVertex2f(x + 14, y + 30); glVertex2f(x + 2, y + 30);
    glVertex2f(x + 18, y + 17); glVertex2f(x + 18, y + 30);
    glVertex2f(x + 30, y + 30); glVertex2f(x + 30, y + 17);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum mode[3] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    static const GLfloat behind[4] = {0, 0, -1, 0};
    static const GLfloat front[4] = {0.9f, 0.55f, 0.15f, 1}, back[4] = {0.2f, 0.4f, 0.95f, 1};
    int r, c;
    scene_begin(128, 64, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_POSITION, behind);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, back);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (r = 0; r < 2; r++) {
        glFrontFace(r ? GL_CW : GL_CCW);
        for (c = 0; c < 4; c++) {
            if (c == 0) {
                glDisable(GL_CULL_FACE);
            } else {
                glEnable(GL_CULL_FACE);
                glCullFace(mode[c - 1]);
            }
            cell(32.0f * (GLfloat)c, 32.0f * (GLfloat)r);
        }
    }
    return scene_end(argc, argv);
}
