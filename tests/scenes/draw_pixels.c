/* glDrawPixels and glPixelZoom: RGBA, RGB (with alignment 1 and a row length), LUMINANCE
 * and LUMINANCE_ALPHA images at integer and fractional raster positions (rounded), zoomed
 * by 2, by 1.5 and flipped by -1, partly outside the window, depth tested at the raster
 * depth, blended, and compiled into a display list. */
#include "scene.h"

int main(int argc, char **argv)
{
    static GLubyte rgba[8 * 6 * 4], rgb[7 * 5 * 3 + 8], lum[9 * 4], la[5 * 5 * 2];
    int i, j;
    for (j = 0; j < 6; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = rgba + (j * 8 + i) * 4;
            p[0] = (GLubyte)(i * 32);
            p[1] = (GLubyte)(j * 42);
            p[2] = (GLubyte)(255 - i * 20);
            p[3] = (GLubyte)(40 + i * 25);
        }
    for (i = 0; i < (int)sizeof(rgb); i++)
        rgb[i] = (GLubyte)(i * 23);
    for (i = 0; i < (int)sizeof(lum); i++)
        lum[i] = (GLubyte)(i * 7);
    for (i = 0; i < (int)sizeof(la); i++)
        la[i] = (GLubyte)(i * 11);
    scene_begin(96, 64, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glRasterPos2i(2, 2);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glRasterPos2f(12.4f, 2.6f);
    glPixelZoom(2.0f, 2.0f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1.5f, -1.5f);
    glRasterPos2f(32.5f, 14.5f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(-1.0f, 1.0f);
    glRasterPos2i(60, 2);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1.0f, 1.0f);
    /* RGB with alignment 1 and a row length of 7 for a 5-wide image. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glRasterPos2i(2, 20);
    glDrawPixels(5, 5, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glRasterPos2i(10, 20);
    glDrawPixels(9, 4, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glRasterPos2i(22, 20);
    glDrawPixels(5, 5, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* Partly outside the window. */
    glRasterPos2i(90, 60);
    glPixelZoom(3.0f, 3.0f);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glPixelZoom(1.0f, 1.0f);
    /* Depth tested: a quad at depth 0.5 hides the image drawn behind it. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.6f, 0.1f, 0.1f);
    glBegin(GL_QUADS);
    glVertex3f(40, 30, 0); glVertex3f(60, 30, 0); glVertex3f(60, 50, 0); glVertex3f(40, 50, 0);
    glEnd();
    glRasterPos3f(36, 34, 0.5f); /* in front */
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glRasterPos3f(52, 34, -0.5f); /* behind */
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    glDisable(GL_DEPTH_TEST);
    /* Blended with the image's alpha, from a display list. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glRasterPos2i(66, 30);
        glPixelZoom(2.0f, 3.0f);
        glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glPixelZoom(1.0f, 1.0f);
        glEndList();
        rgba[0] = 0; /* the list keeps the image as it was */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glCallList(l);
        glDisable(GL_BLEND);
    }
    return scene_end(argc, argv);
}
