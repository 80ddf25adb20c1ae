/* Display lists: GL_COMPILE and GL_COMPILE_AND_EXECUTE; smooth-shaded quads, a quad
 * strip, a polygon and a fan compiled into a list (Mesa draws list quads split the
 * other way from immediate mode); a nested list with matrix operations; glCallLists
 * with every name type and glListBase; a lit list with materials and lights; a
 * constant-colour list in perspective; a bitmap unpacked when compiled; a deleted list
 * that draws nothing; and commands that are not compiled (glPixelStore) running at once. */
#include "scene.h"
#include <math.h>

static const GLubyte glyph[8] = {0x18, 0x3c, 0x66, 0xc3, 0xff, 0xc3, 0xc3, 0x00};

static void quads(void)
{
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(2, 2);
    glColor3f(0, 1, 0); glVertex2f(30, 4);
    glColor3f(0, 0, 1); glVertex2f(28, 30);
    glColor3f(1, 1, 0); glVertex2f(4, 26);
    glColor3f(0, 1, 1); glVertex2f(34, 2);
    glColor3f(1, 0, 1); glVertex2f(60, 8);
    glColor3f(1, 1, 1); glVertex2f(62, 28);
    glColor3f(0.2f, 0.2f, 0.2f); glVertex2f(36, 31);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    glColor3f(1, 0, 0); glVertex2f(66, 2);
    glColor3f(0, 1, 0); glVertex2f(66, 30);
    glColor3f(0, 0, 1); glVertex2f(80, 4);
    glColor3f(1, 1, 0); glVertex2f(82, 28);
    glColor3f(0, 1, 1); glVertex2f(94, 2);
    glColor3f(1, 0, 1); glVertex2f(95, 30);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 1); glVertex2f(98, 2);
    glColor3f(0, 1, 1); glVertex2f(126, 6);
    glColor3f(1, 1, 1); glVertex2f(124, 28);
    glColor3f(0.5f, 0, 0); glVertex2f(112, 31);
    glColor3f(0, 0.5f, 0); glVertex2f(100, 24);
    glEnd();
}

int main(int argc, char **argv)
{
    GLuint base, first, lit, deleted, star;
    static const GLubyte ub[3] = {0, 1, 2};
    static const GLshort sh[3] = {0, 1, 2};
    static const GLfloat fl[3] = {0.0f, 1.0f, 2.0f};
    static const GLubyte two[6] = {0, 0, 0, 1, 0, 2};
    scene_begin(128, 96, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Smooth quads, strip and polygon, compiled then called. */
    first = glGenLists(1);
    glNewList(first, GL_COMPILE);
    quads();
    glEndList();
    glCallList(first);

    /* Three small lists called by glCallLists with several name types. */
    base = glGenLists(3);
    glNewList(base, GL_COMPILE);
    glColor3f(1.0f, 0.5f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0); glVertex2f(6, 0); glVertex2f(3, 6);
    glEnd();
    glTranslatef(8, 0, 0);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glColor3f(0.0f, 0.8f, 0.4f);
    glBegin(GL_QUADS);
    glVertex2f(0, 0); glVertex2f(6, 0); glVertex2f(6, 6); glVertex2f(0, 6);
    glEnd();
    glTranslatef(8, 0, 0);
    glEndList();
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE); /* drawn now, at the origin */
    glColor3f(0.3f, 0.6f, 1.0f);
    glBegin(GL_LINE_LOOP);
    /* (glVertex3f: its common case must record, as the general one does.) */
    glVertex3f(1, 1, 0); glVertex3f(5, 1, 0); glVertex3f(5, 5, 0); glVertex3f(1, 5, 0);
    glEnd();
    glTranslatef(8, 0, 0);
    glEndList();
    glLoadIdentity();
    glListBase(base);
    glPushMatrix();
    glTranslatef(2, 36, 0);
    glCallLists(3, GL_UNSIGNED_BYTE, ub);
    glCallLists(3, GL_SHORT, sh);
    glCallLists(3, GL_FLOAT, fl);
    glCallLists(3, GL_2_BYTES, two);
    glPopMatrix();
    glListBase(0);

    /* A nested list with matrix operations: a star of rotated thin quads. */
    star = glGenLists(1);
    glNewList(star, GL_COMPILE);
    glPushMatrix();
    glRotatef(15.0f, 0, 0, 1);
    glCallList(base + 1);
    glPopMatrix();
    glEndList();
    glPushMatrix();
    glTranslatef(110, 40, 0);
    {
        int i;
        for (i = 0; i < 6; i++) {
            glRotatef(60.0f, 0, 0, 1);
            glCallList(star);
        }
    }
    glPopMatrix();

    /* A lit, perspective list with its own light and material. */
    lit = glGenLists(1);
    glNewList(lit, GL_COMPILE);
    {
        static const GLfloat pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
        static const GLfloat dif[4] = {0.9f, 0.4f, 0.2f, 1.0f};
        static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        int i, j;
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glEnable(GL_LIGHT0);
        glEnable(GL_LIGHTING);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
        for (i = 0; i < 8; i++) {
            glBegin(GL_QUAD_STRIP);
            for (j = 0; j <= 12; j++) {
                float a = 6.2831853f * (float)j / 12.0f;
                float z0 = -1.0f + 0.25f * (float)i, z1 = z0 + 0.25f;
                glNormal3f(cosf(a), sinf(a), 0.0f);
                glVertex3f(cosf(a), sinf(a), z0);
                glVertex3f(cosf(a), sinf(a), z1);
            }
            glEnd();
        }
        glDisable(GL_LIGHTING);
    }
    glEndList();
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glViewport(64, 44, 48, 36);
    glTranslatef(0, 0, -4.5f);
    glRotatef(60.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 1, 0);
    glEnable(GL_DEPTH_TEST);
    glCallList(lit);
    /* A constant-colour list in perspective: lines and a triangle. */
    {
        GLuint wire = glGenLists(1);
        glNewList(wire, GL_COMPILE);
        glColor3f(0.7f, 0.3f, 0.9f);
        glBegin(GL_LINE_LOOP);
        glVertex3f(-1.3f, -1.3f, -1.0f); glVertex3f(1.3f, -1.3f, -1.0f);
        glVertex3f(1.3f, 1.3f, 1.0f); glVertex3f(-1.3f, 1.3f, 1.0f);
        glEnd();
        glEndList();
        glCallList(wire);
    }
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, 128, 96);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* A bitmap unpacked when the list is compiled (alignment 1 then); the unpack
     * state at execution does not matter. glPixelStorei is not compiled. */
    {
        GLuint text = glGenLists(1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glNewList(text, GL_COMPILE);
        glColor3f(1.0f, 1.0f, 0.3f);
        glRasterPos2i(4, 70);
        glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, glyph);
        glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, glyph);
        glEndList();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
        glCallList(text);
        glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    }

    /* A deleted list draws nothing. */
    deleted = glGenLists(1);
    glNewList(deleted, GL_COMPILE);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(40, 60); glVertex2f(60, 60); glVertex2f(50, 80);
    glEnd();
    glEndList();
    glDeleteLists(deleted, 1);
    glCallList(deleted);
    if (glIsList(deleted) || !glIsList(first) || glGetError() != GL_NO_ERROR)
        return 3;
    return scene_end(argc, argv);
}
