/* Every glColor entry point: 3 and 4 components, scalar and vector, for
 * GLbyte, GLshort, GLint, GLfloat, GLdouble, GLubyte, GLushort and GLuint.
 * Each sets the current colour of one flat cell in an 8 x 4 grid (columns:
 * b s i f d ub us ui; rows: 3, 4, 3v, 4v). Signed integer values include 0,
 * the extremes and negative values (clamped to 0), so the signed-to-float
 * rule shows; alpha lands in the buffer's alpha channel. */
#include "scene.h"

static int cell_n;

static void cell(void)
{
    GLfloat x = 1.0f + 9.0f * (GLfloat)(cell_n % 8), y = 1.0f + 8.0f * (GLfloat)(cell_n / 8);
    cell_n++;
    glBegin(GL_QUADS);
    glVertex2f(x, y); glVertex2f(x + 8.0f, y);
    glVertex2f(x + 8.0f, y + 7.0f); glVertex2f(x, y + 7.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLbyte b3[3] = {-128, 100, 0}, b4[4] = {127, -1, 77, 90};
    static const GLshort s3[3] = {0, 32767, 12000}, s4[4] = {-32768, 20000, 8000, 32767};
    static const GLint i3[3] = {700000000, -5, 2147483647}, i4[4] = {1, 2000000000, 0, 1500000000};
    static const GLfloat f3[3] = {0.9f, 0.05f, 0.6f}, f4[4] = {0.2f, 0.8f, 0.45f, 0.35f};
    static const GLdouble d3[3] = {0.123, 0.456, 0.789}, d4[4] = {1.0, 0.0, 0.62, 0.74};
    static const GLubyte ub3[3] = {1, 254, 77}, ub4[4] = {33, 66, 99, 132};
    static const GLushort us3[3] = {50000, 1000, 65535}, us4[4] = {30000, 0, 40000, 45000};
    static const GLuint ui3[3] = {123456789u, 4000000000u, 3000000000u},
                        ui4[4] = {4294967295u, 1000000000u, 0u, 2500000000u};
    scene_begin(73, 33, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);

    glColor3b(127, 0, 50); cell();
    glColor3s(32767, 0, 16384); cell();
    glColor3i(2147483647, 0, 1 << 30); cell();
    glColor3f(0.25f, 0.75f, 0.6f); cell();
    glColor3d(0.3, 0.7, 0.95); cell();
    glColor3ub(255, 0, 128); cell();
    glColor3us(65535, 0, 32768); cell();
    glColor3ui(4294967295u, 0u, 0x90000000u); cell();

    glColor4b(-128, 100, 127, 63); cell();
    glColor4s(-1, 12000, 32767, 20000); cell();
    glColor4i(-5, 1000000000, 2147483647, 700000000); cell();
    glColor4f(0.15f, 0.9f, 0.33f, 0.66f); cell();
    glColor4d(0.9, 0.15, 0.66, 0.2); cell();
    glColor4ub(10, 200, 77, 150); cell();
    glColor4us(1000, 50000, 30000, 40000); cell();
    glColor4ui(1000000000u, 3000000000u, 123456789u, 4000000000u); cell();

    glColor3bv(b3); cell();
    glColor3sv(s3); cell();
    glColor3iv(i3); cell();
    glColor3fv(f3); cell();
    glColor3dv(d3); cell();
    glColor3ubv(ub3); cell();
    glColor3usv(us3); cell();
    glColor3uiv(ui3); cell();

    glColor4bv(b4); cell();
    glColor4sv(s4); cell();
    glColor4iv(i4); cell();
    glColor4fv(f4); cell();
    glColor4dv(d4); cell();
    glColor4ubv(ub4); cell();
    glColor4usv(us4); cell();
    glColor4uiv(ui4); cell();
    return scene_end(argc, argv);
}
