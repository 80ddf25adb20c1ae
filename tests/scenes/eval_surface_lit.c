/* Evaluators, two parameters, lit: Bezier patches drawn by glEvalMesh2(GL_FILL) in
 * perspective with GL_AUTO_NORMAL, one viewport each, for the orders that take each
 * branch of Mesa's de Casteljau scheme (2x2, 2x4, 4x2, 3x5, 5x3, 4x4); the 4x4 patch
 * again with a GL_MAP2_NORMAL map instead; a rational patch (GL_MAP2_VERTEX_4, weights
 * other than 1) with GL_AUTO_NORMAL; and a patch whose GL_MAP2_COLOR_4 colours feed
 * GL_COLOR_MATERIAL. */
#include "scene.h"
#include <math.h>

#define MAXO 6
static GLfloat net[MAXO][MAXO][4];

/* A wavy net of uorder x vorder points over [-1, 1]^2, with w = 1 (or varying). */
static void make_net(int uorder, int vorder, int rational)
{
    int i, j;
    for (i = 0; i < uorder; i++)
        for (j = 0; j < vorder; j++) {
            GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)(uorder - 1);
            GLfloat y = -1.0f + 2.0f * (GLfloat)j / (GLfloat)(vorder - 1);
            GLfloat z = 0.6f * sinf(1.7f * (GLfloat)i + 0.9f * (GLfloat)j) - 0.2f * x * y;
            GLfloat w = rational ? 1.0f + 0.5f * (GLfloat)((i + j) % 2) : 1.0f;
            net[i][j][0] = x * w;
            net[i][j][1] = y * w;
            net[i][j][2] = z * w;
            net[i][j][3] = w;
        }
}

static void view(int col, int row)
{
    glViewport(col * 64, row * 64, 64, 64);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f + 20.0f * (GLfloat)col, 0.0f, 0.0f, 1.0f);
}

/* A patch of the given orders from `net`, with a 4-float stride between points. */
static void patch(int uorder, int vorder, int rational, int segments)
{
    make_net(uorder, vorder, rational);
    if (rational) {
        glMap2f(GL_MAP2_VERTEX_4, 0.0f, 1.0f, MAXO * 4, uorder, 0.0f, 1.0f, 4, vorder,
                &net[0][0][0]);
        glEnable(GL_MAP2_VERTEX_4);
    } else {
        glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, MAXO * 4, uorder, 0.0f, 1.0f, 4, vorder,
                &net[0][0][0]);
        glEnable(GL_MAP2_VERTEX_3);
    }
    glMapGrid2f(segments, 0.0f, 1.0f, segments, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, segments, 0, segments);
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_MAP2_VERTEX_3);
}

int main(int argc, char **argv)
{
    static const GLfloat pos[4] = {-1.0f, 2.0f, 3.0f, 0.0f};
    static const GLfloat spec[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat diffuse[4] = {0.3f, 0.6f, 0.9f, 1.0f};
    static const GLfloat back[4] = {0.9f, 0.4f, 0.2f, 1.0f};
    static const GLfloat normals[2][2][3] = {{{-0.6f, -0.3f, 1.0f}, {-0.4f, 0.5f, 1.0f}},
                                             {{0.5f, -0.5f, 1.0f}, {0.6f, 0.4f, 1.0f}}};
    static const GLfloat colors[2][2][4] = {{{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}},
                                            {{0.2f, 0.3f, 1, 1}, {1, 1, 0.3f, 1}}};
    scene_begin(256, 128, OSMESA_RGBA);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    /* glEvalMesh2's strips run clockwise in (u, v): the side the normals face is CW. */
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    glEnable(GL_AUTO_NORMAL);
    view(0, 1); patch(2, 2, 0, 4);
    view(1, 1); patch(2, 4, 0, 10);
    view(2, 1); patch(4, 2, 0, 10);
    view(3, 1); patch(4, 4, 0, 12);
    view(0, 0); patch(3, 5, 0, 12);
    view(1, 0); patch(5, 3, 0, 12);
    view(2, 0); patch(3, 4, 1, 12);

    /* The 4x4 patch with a bilinear normal map (not unit length: GL_NORMALIZE) and the
     * colour map driving the diffuse colour. */
    glDisable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glMap2f(GL_MAP2_NORMAL, 0.0f, 1.0f, 6, 2, 0.0f, 1.0f, 3, 2, &normals[0][0][0]);
    glEnable(GL_MAP2_NORMAL);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 8, 2, 0.0f, 1.0f, 4, 2, &colors[0][0][0]);
    glEnable(GL_MAP2_COLOR_4);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    view(3, 0); patch(4, 4, 0, 12);
    return scene_end(argc, argv);
}
