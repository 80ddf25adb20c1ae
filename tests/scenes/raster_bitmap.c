/* glRasterPos and glBitmap: glyph-like bitmaps at integer and fractional raster
 * positions (including ones a hair below an integer, which Mesa's epsilon rounds
 * up), with origins and moves, the unpack state (alignment 1 and 4, row length,
 * skipped rows and pixels, LSB first), a NULL bitmap that only moves the raster
 * position, bitmaps partly outside the window and the scissor box, a clipped
 * (invalid) raster position that must draw nothing, the raster colour taken when
 * glRasterPos is called (not when glBitmap is), depth testing at the raster
 * depth, and a raster position lit by a light. */
#include "scene.h"

static const GLubyte letter_f[13] = {
    0x00, 0x00, 0xc0, 0xc0, 0xc0, 0xc0, 0xc0, 0xfc, 0xc0, 0xc0, 0xc0, 0xff, 0xff,
};

int main(int argc, char **argv)
{
    static GLubyte wide[4 * 10];
    int i;
    for (i = 0; i < 40; i++)
        wide[i] = (GLubyte)(0x5a ^ (i * 37));
    scene_begin(96, 64, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* A row of letters, advanced by the bitmap's move. */
    glColor3f(1.0f, 0.8f, 0.2f);
    glRasterPos2i(2, 50);
    for (i = 0; i < 6; i++)
        glBitmap(8, 13, 0.0f, 2.0f, 9.0f, 0.0f, letter_f);

    /* Fractional positions: 0.5, just below an integer, negative origin. */
    glColor3f(0.3f, 1.0f, 0.4f);
    glRasterPos2f(60.5f, 50.0f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glRasterPos2f(70.0f - 0.00005f, 49.99995f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glRasterPos2f(80.0f, 47.0f);
    glBitmap(8, 13, -1.5f, -2.25f, 0.0f, 0.0f, letter_f);

    /* The colour is latched by glRasterPos, not by glBitmap. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glRasterPos2i(2, 30);
    glColor3f(0.0f, 0.0f, 1.0f);
    glBitmap(8, 13, 0.0f, 0.0f, 10.0f, 0.0f, letter_f);
    /* A NULL bitmap only moves; then the colour set above still applies. */
    glBitmap(0, 0, 0.0f, 0.0f, 5.0f, -3.0f, NULL);
    glBitmap(8, 13, 0.0f, 0.0f, 10.0f, 0.0f, letter_f);

    /* Unpack alignment 4 with row length and skips, and LSB-first bits. */
    glColor3f(0.9f, 0.9f, 0.9f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 30);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glRasterPos2i(40, 28);
    glBitmap(20, 8, 0.0f, 0.0f, 0.0f, 0.0f, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glRasterPos2i(64, 28);
    glBitmap(20, 8, 0.0f, 0.0f, 0.0f, 0.0f, wide);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Partly outside the window (left and bottom via the origin), and scissored. */
    glColor3f(1.0f, 0.5f, 1.0f);
    glRasterPos2i(0, 0);
    glBitmap(8, 13, 3.0f, 6.0f, 0.0f, 0.0f, letter_f);
    glRasterPos2i(90, 2);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(12, 0, 5, 10);
    glRasterPos2i(10, 1);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glDisable(GL_SCISSOR_TEST);

    /* An invalid raster position draws nothing, even after a move. */
    glRasterPos2i(-5, 10);
    glBitmap(0, 0, 0.0f, 0.0f, 30.0f, 0.0f, NULL);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);

    /* Depth: a quad at z = 0 (depth 0.5); letters in front pass, behind fail. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.2f, 0.4f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(20.0f, 2.0f, 0.0f);
    glVertex3f(50.0f, 2.0f, 0.0f);
    glVertex3f(50.0f, 20.0f, 0.0f);
    glVertex3f(20.0f, 20.0f, 0.0f);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.0f);
    glRasterPos3f(24.0f, 5.0f, 0.5f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glRasterPos3f(36.0f, 5.0f, -0.5f);
    glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    glDisable(GL_DEPTH_TEST);

    /* A lit raster position takes the lit colour. */
    {
        static const GLfloat pos[4] = {0.0f, 0.0f, 1.0f, 0.0f};
        static const GLfloat diffuse[4] = {0.2f, 0.9f, 0.5f, 1.0f};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glNormal3f(0.0f, 0.6f, 0.8f);
        glRasterPos2i(56, 5);
        glDisable(GL_LIGHTING);
        glBitmap(8, 13, 0.0f, 0.0f, 0.0f, 0.0f, letter_f);
    }
    return scene_end(argc, argv);
}
