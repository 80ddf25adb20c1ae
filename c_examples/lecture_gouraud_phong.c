/* lecture_gouraud_phong.c: Gouraud versus Phong shading on a coarse sphere with a tight
 * highlight. Gouraud shading (left, GL_SMOOTH) lights the vertices and interpolates their
 * colours, so a highlight between vertices is smeared into a polygonal blob or missed. Phong
 * shading (right) interpolates the normals and lights every pixel, so the highlight is round
 * and sharp. Fixed-function GL only has Gouraud; the right half asks for litgl's
 * GL_WIN_phong_shading extension, and where that is missing (Mesa) it shows Gouraud too. */
#include "example.h"
#include <math.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* glShadeModel mode of GL_WIN_phong_shading */
#endif

static const double PI = 3.14159265358979323846;

#define PANEL 240
#define SLICES 12 /* deliberately coarse */
#define STACKS 8

static const GLfloat colour[4] = {0.2f, 0.35f, 0.8f, 1.0f};
static const GLfloat specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
static const GLfloat shininess = 60.0f; /* a tight highlight */
static const GLfloat light_dir[4] = {-0.6f, 0.7f, 1.0f, 0.0f};

/* A unit sphere (poles on the y axis); the normal at a point is the point itself. */
static void draw_sphere(void)
{
    int i, j, k;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * j / SLICES;
            for (k = 1; k >= 0; k--) {
                double lat = PI * ((double)(i + k) / STACKS - 0.5);
                double x = cos(lat) * sin(lon), y = sin(lat), z = cos(lat) * cos(lon);
                glNormal3d(x, y, z);
                glVertex3d(x, y, z);
            }
        }
        glEnd();
    }
}

/* Whether the space-separated extension string lists name as a whole word. */
static int has_extension(const char *name)
{
    const char *list = (const char *)glGetString(GL_EXTENSIONS), *p;
    size_t n = strlen(name);
    for (p = list; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return 1;
    return 0;
}

int main(int argc, char **argv)
{
    const double znear = 2.0, top = znear * tan(30.0 * PI / 360.0); /* 30 degree view */
    int phong;

    example_begin(2 * PANEL, PANEL);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, znear, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glLightfv(GL_LIGHT0, GL_POSITION, light_dir); /* eye coordinates */
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);

    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(10.0f, 1.0f, 0.0f, 0.0f); /* a pole a little towards the viewer */

    /* Left: Gouraud shading. */
    glViewport(0, 0, PANEL, PANEL);
    glShadeModel(GL_SMOOTH);
    draw_sphere();

    /* Right: Phong shading if the extension is there. Without it glShadeModel(GL_PHONG_WIN)
     * is an invalid enum: GL records GL_INVALID_ENUM, keeps GL_SMOOTH, and the error is read
     * (and so cleared) here so that nothing after is affected. */
    while (glGetError() != GL_NO_ERROR) {
    }
    phong = has_extension("GL_WIN_phong_shading");
    glShadeModel(GL_PHONG_WIN);
    if (glGetError() != GL_NO_ERROR)
        phong = 0;
    printf("GL_WIN_phong_shading %s: the right half is %s shaded\n",
           phong ? "available" : "not available", phong ? "Phong" : "Gouraud");
    glViewport(PANEL, 0, PANEL, PANEL);
    draw_sphere();

    glShadeModel(GL_SMOOTH);
    return example_end(argc, argv, "lecture_gouraud_phong");
}
