/* User clip planes (glClipPlane with GL_CLIP_PLANE0..5): a lit sphere cut by one plane,
 * a cube cut by three (specified under different modelview matrices, which move with
 * them), lines and points cut, a plane in a display list, a raster position clipped by a
 * plane, and glGetClipPlane's eye-space equation used to draw the cut. */
#include "scene.h"
#include <math.h>

static void sphere(float r)
{
    int i, j;
    for (i = 0; i < 12; i++) {
        float a0 = 3.14159f * ((float)i / 12.0f - 0.5f), a1 = 3.14159f * ((float)(i + 1) / 12.0f - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 16; j++) {
            float b = 6.28318f * (float)j / 16.0f;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(r * cosf(a1) * cosf(b), r * sinf(a1), r * cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(r * cosf(a0) * cosf(b), r * sinf(a0), r * cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLdouble cut[4] = {1.0, 0.3, 0.0, 0.1};
    static const GLdouble c1[4] = {0.0, -1.0, 0.0, 0.5}, c2[4] = {-1.0, 0.0, 0.0, 0.4};
    static const GLdouble c3[4] = {0.3, 0.3, 1.0, 0.2};
    static const GLfloat lpos[4] = {0.5f, 1.0f, 1.0f, 0.0f};
    GLdouble back[4];
    int i;
    scene_begin(128, 64, OSMESA_RGBA);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -0.5, 0.5, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    /* A sphere cut by one plane, seen into (two-sided lighting shows the inside). */
    glPushMatrix();
    glTranslatef(-1.6f, 0.0f, -4.0f);
    glRotatef(30.0f, 0, 1, 0);
    glClipPlane(GL_CLIP_PLANE0, cut);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_LIGHTING);
    sphere(0.8f);
    glDisable(GL_LIGHTING);
    glGetClipPlane(GL_CLIP_PLANE0, back);
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
    /* A cube cut by three planes given under different transforms, in a list. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glClipPlane(GL_CLIP_PLANE1, c1);
        glEndList();
        glPushMatrix();
        glTranslatef(0.4f, 0.0f, -4.5f);
        glRotatef(35.0f, 1, 1, 0);
        glCallList(l);
        glRotatef(20.0f, 0, 0, 1);
        glClipPlane(GL_CLIP_PLANE2, c2);
        glClipPlane(GL_CLIP_PLANE5, c3);
        glEnable(GL_CLIP_PLANE1);
        glEnable(GL_CLIP_PLANE2);
        glEnable(GL_CLIP_PLANE5);
        glBegin(GL_QUADS);
        for (i = 0; i < 6; i++) {
            static const float n[6][3] = {{1,0,0},{-1,0,0},{0,1,0},{0,-1,0},{0,0,1},{0,0,-1}};
            float u[3], v[3], s = 0.7f;
            int k;
            for (k = 0; k < 3; k++) {
                u[k] = n[i][(k + 1) % 3];
                v[k] = n[i][(k + 2) % 3];
            }
            glColor3f(0.3f + 0.12f * (float)i, 0.9f - 0.1f * (float)i, 0.4f);
            glVertex3f(s * (n[i][0] - u[0] - v[0]), s * (n[i][1] - u[1] - v[1]), s * (n[i][2] - u[2] - v[2]));
            glVertex3f(s * (n[i][0] + u[0] - v[0]), s * (n[i][1] + u[1] - v[1]), s * (n[i][2] + u[2] - v[2]));
            glVertex3f(s * (n[i][0] + u[0] + v[0]), s * (n[i][1] + u[1] + v[1]), s * (n[i][2] + u[2] + v[2]));
            glVertex3f(s * (n[i][0] - u[0] + v[0]), s * (n[i][1] - u[1] + v[1]), s * (n[i][2] - u[2] + v[2]));
        }
        glEnd();
        /* Lines and points through the cut. */
        glColor3f(1, 1, 1);
        glBegin(GL_LINES);
        for (i = 0; i < 9; i++) {
            glVertex3f(-1.0f, -1.0f + 0.25f * (float)i, 0.8f);
            glVertex3f(1.0f, -0.6f + 0.2f * (float)i, -0.8f);
        }
        glEnd();
        glPointSize(3.0f);
        glBegin(GL_POINTS);
        for (i = 0; i < 9; i++)
            glVertex3f(-0.9f + 0.22f * (float)i, 0.9f, 0.0f);
        glEnd();
        glDisable(GL_CLIP_PLANE1);
        glDisable(GL_CLIP_PLANE2);
        glDisable(GL_CLIP_PLANE5);
        glPopMatrix();
    }
    /* A raster position outside an enabled plane is invalid. */
    {
        static const GLubyte dot[4] = {0xF0, 0xF0, 0xF0, 0xF0};
        static const GLdouble left[4] = {1.0, 0.0, 0.0, 0.0};
        GLint valid;
        glPushMatrix();
        glTranslatef(0.0f, 0.0f, -4.0f);
        glClipPlane(GL_CLIP_PLANE3, left);
        glEnable(GL_CLIP_PLANE3);
        glColor3f(1.0f, 0.3f, 0.3f);
        glRasterPos3f(1.5f, -0.8f, 0.0f);
        glBitmap(4, 4, 0, 0, 0, 0, dot);
        glRasterPos3f(-1.5f, -0.8f, 0.0f);
        glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
        glBitmap(4, 4, 0, 0, 0, 0, dot);
        glDisable(GL_CLIP_PLANE3);
        glPopMatrix();
        if (valid)
            return 3;
    }
    if (back[2] != back[2])
        return 4;
    return scene_end(argc, argv);
}
