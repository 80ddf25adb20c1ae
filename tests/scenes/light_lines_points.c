/* Lighting of lines and points: each vertex is lit with its own normal,
 * and lines and points always count as front-facing, so under two-sided
 * lighting they use the front material (green-white) and never the back
 * one (red), even where their normals point away from the viewer. Left: a
 * GL_LINE_STRIP circle (width 2) whose normals point outwards and tilt
 * towards the viewer, so its brightness varies around it; inside it,
 * radial GL_LINES whose normals go from +z at the centre to outwards and
 * slightly away from the viewer at the rim. Right: a 9x9 grid of GL_POINTS
 * (size 4) with normals over a hemisphere (away from the viewer outside
 * it), specular shininess 20. */
#include "scene.h"
#include <math.h>

#define PI 3.14159265358979323846

int main(int argc, char **argv)
{
    static const GLfloat dir[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
    static const GLfloat dif[4] = {0.6f, 0.9f, 0.7f, 1}, red[4] = {1.0f, 0.1f, 0.1f, 1};
    static const GLfloat spec[4] = {0.7f, 0.7f, 0.7f, 1};
    int i, j;
    scene_begin(128, 64, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialfv(GL_BACK, GL_DIFFUSE, red);
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 40; i++) {
        double a = 2.0 * PI * i / 40;
        glNormal3f((GLfloat)(0.8 * cos(a)), (GLfloat)(0.8 * sin(a)), 0.6f);
        glVertex2f((GLfloat)(32.0 + 27.0 * cos(a)), (GLfloat)(32.0 + 27.0 * sin(a)));
    }
    glEnd();
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 16; i++) {
        double a = 2.0 * PI * (i + 0.5) / 16;
        glNormal3f(0.0f, 0.0f, 1.0f);
        glVertex2f((GLfloat)(32.0 + 3.0 * cos(a)), (GLfloat)(32.0 + 3.0 * sin(a)));
        glNormal3f((GLfloat)cos(a), (GLfloat)sin(a), -0.3f);
        glVertex2f((GLfloat)(32.0 + 22.0 * cos(a)), (GLfloat)(32.0 + 22.0 * sin(a)));
    }
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (j = 0; j < 9; j++) {
        for (i = 0; i < 9; i++) {
            GLfloat x = ((GLfloat)i - 4.0f) / 4.5f, y = ((GLfloat)j - 4.0f) / 4.5f;
            GLfloat z2 = 1.0f - x * x - y * y;
            glNormal3f(x, y, z2 > 0.0f ? (GLfloat)sqrt(z2) : -0.5f);
            glVertex2f(68.0f + 6.5f * (GLfloat)i, 6.0f + 6.5f * (GLfloat)j);
        }
    }
    glEnd();
    return scene_end(argc, argv);
}
