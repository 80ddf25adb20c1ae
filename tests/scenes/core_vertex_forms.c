/* Every glVertex entry point: 2, 3 and 4 components of GLshort, GLint,
 * GLfloat and GLdouble, scalar and vector (24 functions), one small triangle
 * each in a 4 x 6 grid (columns s i f d; rows 2, 3, 4, 2v, 3v, 4v). The
 * 4-component forms use w = 2 or w = 0.5 with x, y, z scaled to match, so
 * they land where the others do after the perspective divide. glNormal3 in
 * all its forms is called in between and must have no visible effect. */
#include "scene.h"

static void cell(int c, int r)
{
    glColor3f(0.3f + 0.23f * (GLfloat)c, (GLfloat)(r % 3) * 0.45f + 0.1f, r < 3 ? 1.0f : 0.3f);
}

int main(int argc, char **argv)
{
    static const GLshort s2[3][2] = {{2, 31}, {11, 32}, {4, 39}};
    static const GLint i2[3][2] = {{14, 31}, {23, 32}, {16, 39}};
    static const GLfloat f2[3][2] = {{26.5f, 31.5f}, {35.5f, 32.25f}, {28.5f, 39.5f}};
    static const GLdouble d2[3][2] = {{38.25, 31.0}, {47.5, 32.5}, {40.75, 39.75}};
    static const GLshort s3[3][3] = {{2, 41, 0}, {11, 42, 0}, {4, 49, 0}};
    static const GLint i3[3][3] = {{14, 41, 0}, {23, 42, 0}, {16, 49, 0}};
    static const GLfloat f3[3][3] = {{26.5f, 41.5f, 0.5f}, {35.5f, 42.25f, 0}, {28.5f, 49.5f, 0}};
    static const GLdouble d3[3][3] = {{38.25, 41.0, 0}, {47.5, 42.5, -0.5}, {40.75, 49.75, 0}};
    static const GLshort s4[3][4] = {{4, 102, 0, 2}, {22, 104, 0, 2}, {8, 118, 0, 2}};
    static const GLint i4[3][4] = {{28, 102, 0, 2}, {46, 104, 0, 2}, {32, 118, 0, 2}};
    static const GLfloat f4[3][4] = {{13.25f, 25.75f, 0, 0.5f}, {17.75f, 26.125f, 0, 0.5f}, {14.25f, 29.75f, 0, 0.5f}};
    static const GLdouble d4[3][4] = {{76.5, 102.0, 0, 2}, {95.0, 105.0, 0, 2}, {81.5, 119.5, 0, 2}};
    static const GLbyte nb[3] = {0, 127, -128};
    static const GLshort ns[3] = {1, 2, 3};
    static const GLint ni[3] = {5, 6, 7};
    static const GLfloat nf[3] = {0.0f, 0.0f, 1.0f};
    static const GLdouble nd[3] = {1.0, 0.0, 0.0};
    int k;
    scene_begin(50, 62, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLES);
    glNormal3b(1, 2, 3); glNormal3bv(nb);
    cell(0, 0); glVertex2s(2, 1); glVertex2s(11, 2); glVertex2s(4, 9);
    cell(1, 0); glVertex2i(14, 1); glVertex2i(23, 2); glVertex2i(16, 9);
    glNormal3s(4, 5, 6); glNormal3sv(ns);
    cell(2, 0); glVertex2f(26.5f, 1.5f); glVertex2f(35.5f, 2.25f); glVertex2f(28.5f, 9.5f);
    cell(3, 0); glVertex2d(38.25, 1.0); glVertex2d(47.5, 2.5); glVertex2d(40.75, 9.75);
    glNormal3i(7, 8, 9); glNormal3iv(ni);
    cell(0, 1); glVertex3s(2, 11, 0); glVertex3s(11, 12, 0); glVertex3s(4, 19, 0);
    cell(1, 1); glVertex3i(14, 11, 0); glVertex3i(23, 12, 0); glVertex3i(16, 19, 0);
    glNormal3f(0.1f, 0.2f, 0.3f); glNormal3fv(nf);
    cell(2, 1); glVertex3f(26.5f, 11.5f, 0.5f); glVertex3f(35.5f, 12.25f, 0); glVertex3f(28.5f, 19.5f, 0);
    cell(3, 1); glVertex3d(38.25, 11.0, 0); glVertex3d(47.5, 12.5, -0.5); glVertex3d(40.75, 19.75, 0);
    glNormal3d(0.4, 0.5, 0.6); glNormal3dv(nd);
    cell(0, 2); glVertex4s(4, 42, 0, 2); glVertex4s(22, 44, 0, 2); glVertex4s(8, 58, 0, 2);
    cell(1, 2); glVertex4i(28, 42, 0, 2); glVertex4i(46, 44, 0, 2); glVertex4i(32, 58, 0, 2);
    cell(2, 2); glVertex4f(13.25f, 10.75f, 0, 0.5f); glVertex4f(17.75f, 11.125f, 0, 0.5f); glVertex4f(14.25f, 14.75f, 0, 0.5f);
    cell(3, 2); glVertex4d(76.5, 42.0, 0, 2); glVertex4d(95.0, 45.0, 0, 2); glVertex4d(81.5, 59.5, 0, 2);
    for (k = 0; k < 3; k++) { cell(0, 3); glVertex2sv(s2[k]); }
    for (k = 0; k < 3; k++) { cell(1, 3); glVertex2iv(i2[k]); }
    for (k = 0; k < 3; k++) { cell(2, 3); glVertex2fv(f2[k]); }
    for (k = 0; k < 3; k++) { cell(3, 3); glVertex2dv(d2[k]); }
    for (k = 0; k < 3; k++) { cell(0, 4); glVertex3sv(s3[k]); }
    for (k = 0; k < 3; k++) { cell(1, 4); glVertex3iv(i3[k]); }
    for (k = 0; k < 3; k++) { cell(2, 4); glVertex3fv(f3[k]); }
    for (k = 0; k < 3; k++) { cell(3, 4); glVertex3dv(d3[k]); }
    for (k = 0; k < 3; k++) { cell(0, 5); glVertex4sv(s4[k]); }
    for (k = 0; k < 3; k++) { cell(1, 5); glVertex4iv(i4[k]); }
    for (k = 0; k < 3; k++) { cell(2, 5); glVertex4fv(f4[k]); }
    for (k = 0; k < 3; k++) { cell(3, 5); glVertex4dv(d4[k]); }
    glEnd();
    return scene_end(argc, argv);
}
