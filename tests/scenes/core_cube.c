/* A lecture-style unlit scene at 128x128: a perspective (glFrustum) RGB
 * colour cube of six smooth GL_QUADS faces, rotated about two axes, with the
 * depth test on, and a smaller flat-shaded cube pushed halfway into one of its
 * corners so that faces interpenetrate. Back faces are drawn too (no
 * culling); only the depth test hides them. */
#include "scene.h"

static const GLfloat corner[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}
};
static const int face[6][4] = {
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}
};

static void cube(int flat)
{
    int f, v;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        for (v = 0; v < 4; v++) {
            const GLfloat *p = corner[face[f][v]];
            if (flat)
                glColor3f(0.2f + 0.15f * (GLfloat)f, 0.9f - 0.12f * (GLfloat)f, 0.5f);
            else
                glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
            glVertex3fv(p);
        }
    }
    glEnd();
}

int main(int argc, char **argv)
{
    scene_begin(128, 128, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-50.0f, 0.0f, 1.0f, 0.0f);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    cube(0);
    glShadeModel(GL_FLAT);
    glTranslatef(0.9f, 1.0f, 1.1f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.45f, 0.45f, 0.45f);
    cube(1);
    return scene_end(argc, argv);
}
