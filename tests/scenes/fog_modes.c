/* Fog: GL_LINEAR, GL_EXP and GL_EXP2 on a lit, perspective floor and spheres receding
 * into the distance, an unlit smooth strip, flat-shaded quads, lines and points, with a
 * fog colour, start and end, and density; fog disabled again for the last row. */
#include "scene.h"
#include <math.h>

static void sphere(float cx, float cy, float cz, float r)
{
    int i, j;
    for (i = 0; i < 8; i++) {
        float a0 = 3.14159f * ((float)i / 8.0f - 0.5f), a1 = 3.14159f * ((float)(i + 1) / 8.0f - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 12; j++) {
            float b = 6.28318f * (float)j / 12.0f;
            glNormal3f(cosf(a1) * cosf(b), sinf(a1), cosf(a1) * sinf(b));
            glVertex3f(cx + r * cosf(a1) * cosf(b), cy + r * sinf(a1), cz + r * cosf(a1) * sinf(b));
            glNormal3f(cosf(a0) * cosf(b), sinf(a0), cosf(a0) * sinf(b));
            glVertex3f(cx + r * cosf(a0) * cosf(b), cy + r * sinf(a0), cz + r * cosf(a0) * sinf(b));
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    static const GLfloat fogc[4] = {0.6f, 0.65f, 0.7f, 1.0f};
    static const GLfloat lpos[4] = {0.3f, 1.0f, 0.6f, 0.0f};
    static const GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    int m, k;
    scene_begin(144, 64, OSMESA_RGBA);
    glClearColor(0.6f, 0.65f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glFogfv(GL_FOG_COLOR, fogc);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 12.0f);
    glFogf(GL_FOG_DENSITY, 0.18f);
    glEnable(GL_FOG);
    for (m = 0; m < 3; m++) {
        glFogi(GL_FOG_MODE, (GLint)modes[m]);
        glViewport(48 * m, 0, 48, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.66, 0.66, 1.0, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, -0.8f, -2.0f);
        /* Unlit smooth floor. */
        glBegin(GL_QUAD_STRIP);
        for (k = 0; k <= 10; k++) {
            glColor3f(0.2f + 0.06f * (float)k, 0.5f, 0.2f);
            glVertex3f(-1.5f, 0.0f, -(float)k * 1.4f);
            glVertex3f(1.5f, 0.0f, -(float)k * 1.4f);
        }
        glEnd();
        /* Flat quads, lines and points at several depths. */
        glShadeModel(GL_FLAT);
        for (k = 0; k < 5; k++) {
            float zz = -1.0f - 2.5f * (float)k;
            glColor3f(0.9f, 0.3f, 0.1f);
            glBegin(GL_QUADS);
            glVertex3f(-1.4f, 0.05f, zz); glVertex3f(-1.0f, 0.05f, zz);
            glVertex3f(-1.0f, 0.45f, zz); glVertex3f(-1.4f, 0.45f, zz);
            glEnd();
            glColor3f(0.1f, 0.1f, 0.9f);
            glBegin(GL_LINES);
            glVertex3f(0.9f, 0.1f, zz); glVertex3f(1.4f, 0.6f, zz - 1.0f);
            glEnd();
            glPointSize(3.0f);
            glBegin(GL_POINTS);
            glColor3f(1.0f, 1.0f, 0.0f);
            glVertex3f(0.0f, 1.2f, zz);
            glEnd();
        }
        glShadeModel(GL_SMOOTH);
        /* Lit spheres. */
        glLightfv(GL_LIGHT0, GL_POSITION, lpos);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        for (k = 0; k < 4; k++)
            sphere(-0.3f + 0.25f * (float)k, 0.4f, -1.5f - 3.0f * (float)k, 0.35f);
        glDisable(GL_LIGHTING);
    }
    return scene_end(argc, argv);
}
