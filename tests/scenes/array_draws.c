/* Vertex arrays: glDrawArrays in every primitive mode with a colour array (quads split
 * as immediate mode splits them), glDrawElements with byte, short and int indices,
 * glDrawRangeElements, strides and integer component types (short positions, byte
 * normals, unsigned-byte colours), glInterleavedArrays formats, glArrayElement between
 * glBegin and glEnd, a disabled colour array (the current colour, constant, in
 * perspective), a lit indexed grid with a normal array, and glDrawArrays compiled into
 * a display list. */
#include "scene.h"
#include <math.h>

int main(int argc, char **argv)
{
    static GLfloat pos[8][2];
    static GLfloat col[8][3];
    static const GLubyte ub_idx[6] = {0, 1, 2, 2, 3, 0};
    static const GLushort us_idx[4] = {4, 5, 6, 7};
    static const GLuint ui_idx[5] = {0, 2, 4, 6, 7};
    static const GLenum modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                                     GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                     GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    struct { GLshort x, y; GLubyte c[4]; } packed[4] = {
        {100, 4, {255, 0, 0, 255}}, {124, 6, {0, 255, 0, 255}},
        {122, 28, {0, 0, 255, 255}}, {102, 26, {255, 255, 0, 255}}};
    static const GLfloat c3v3[4][6] = {
        {1, 0, 1, 100, 34, 0}, {0, 1, 1, 124, 36, 0}, {1, 1, 1, 122, 58, 0}, {0.5f, 0, 0, 102, 56, 0}};
    int i, m;
    scene_begin(128, 128, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPointSize(2.0f);

    /* Every mode from the same 8 vertices, in a 5 x 2 grid of cells. */
    for (i = 0; i < 8; i++) {
        float a = 0.785398f * (float)i;
        pos[i][0] = 10.0f + 8.0f * cosf(a) * (i & 1 ? 0.6f : 1.0f);
        pos[i][1] = 10.0f + 8.0f * sinf(a) * (i & 1 ? 0.6f : 1.0f);
        col[i][0] = (float)(i & 1);
        col[i][1] = (float)((i >> 1) & 1);
        col[i][2] = (float)((i >> 2) & 1) * 0.8f + 0.2f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    for (m = 0; m < 10; m++) {
        glPushMatrix();
        glTranslatef(20.0f * (float)(m % 5), m < 5 ? 0.0f : 20.0f, 0.0f);
        glDrawArrays(modes[m], 0, 8);
        glPopMatrix();
    }
    /* Indexed draws with each index type, and a range draw. */
    glPushMatrix();
    glTranslatef(0, 40, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, ub_idx);
    glTranslatef(20, 0, 0);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, us_idx);
    glTranslatef(20, 0, 0);
    glDrawRangeElements(GL_TRIANGLE_STRIP, 0, 7, 5, GL_UNSIGNED_INT, ui_idx);
    glPopMatrix();

    /* Packed structs: short positions, unsigned-byte colours, a stride. */
    glVertexPointer(2, GL_SHORT, sizeof(packed[0]), &packed[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(packed[0]), packed[0].c);
    glDrawArrays(GL_QUADS, 0, 4);
    /* Interleaved colour and position. */
    glInterleavedArrays(GL_C3F_V3F, 0, c3v3);
    glDrawArrays(GL_POLYGON, 0, 4);
    /* glArrayElement between glBegin and glEnd. */
    glPushMatrix();
    glTranslatef(0, 30, 0);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    glPopMatrix();
    glDisableClientState(GL_COLOR_ARRAY);

    /* A disabled colour array: the current colour, in perspective. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glViewport(64, 64, 64, 64);
    glTranslatef(0, 0, -3);
    glRotatef(55, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    {
        static GLfloat grid[11 * 11][3];
        static GLfloat nrm[11 * 11][3];
        static GLushort idx[10 * 22];
        int x, y, k = 0;
        for (y = 0; y <= 10; y++)
            for (x = 0; x <= 10; x++) {
                float fx = (float)x / 5.0f - 1.0f, fy = (float)y / 5.0f - 1.0f;
                float z = 0.3f * sinf(3.0f * fx) * cosf(2.0f * fy);
                grid[y * 11 + x][0] = fx;
                grid[y * 11 + x][1] = fy;
                grid[y * 11 + x][2] = z;
                nrm[y * 11 + x][0] = -0.9f * cosf(3.0f * fx) * cosf(2.0f * fy);
                nrm[y * 11 + x][1] = 0.6f * sinf(3.0f * fx) * sinf(2.0f * fy);
                nrm[y * 11 + x][2] = 1.0f;
            }
        glColor3f(0.7f, 0.3f, 0.9f);
        glVertexPointer(3, GL_FLOAT, 0, grid);
        glDrawArrays(GL_LINE_STRIP, 0, 121);
        /* Lit: a normal array, drawn as indexed strips. */
        {
            static const GLfloat lpos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
            glLightfv(GL_LIGHT0, GL_POSITION, lpos);
        }
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_NORMALIZE);
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, nrm);
        glTranslatef(0, 0, -0.4f);
        for (y = 0; y < 10; y++) {
            k = 0;
            for (x = 0; x <= 10; x++) {
                idx[k++] = (GLushort)(y * 11 + x);
                idx[k++] = (GLushort)((y + 1) * 11 + x);
            }
            glDrawElements(GL_TRIANGLE_STRIP, k, GL_UNSIGNED_SHORT, idx);
        }
        glDisableClientState(GL_NORMAL_ARRAY);
        glDisable(GL_LIGHTING);
    }
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, 128, 128);

    /* glDrawArrays compiled into a list (the arrays are read when compiled). */
    {
        GLuint l = glGenLists(1);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, col);
        glNewList(l, GL_COMPILE);
        glDrawArrays(GL_QUADS, 0, 8);
        glEndList();
        for (i = 0; i < 8; i++)
            pos[i][0] += 1000.0f; /* changing the arrays afterwards changes nothing */
        glTranslatef(0, 100, 0);
        glCallList(l);
    }
    return scene_end(argc, argv);
}
