/* lecture_diffuse_sweep.c: six spheres lit by one directional light, their diffuse
 * reflection coefficient rho_d rising from 0 (top left) to 1 (bottom right). A diffuse
 * (Lambertian) surface reflects I_d * rho_d * max(0, n . l): the brightness depends on the
 * angle between the normal n and the direction l to the light, not on where the viewer is,
 * so the spheres have no highlight, just a gradual fall-off towards the terminator. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define COLUMNS 3
#define ROWS 2
#define PANEL 160 /* each sphere gets a PANEL x PANEL viewport */
#define SLICES 48
#define STACKS 32

static const GLfloat rho_d[COLUMNS * ROWS] = {0.0f, 0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
static const GLfloat base_colour[4] = {1.0f, 0.5f, 0.2f, 1.0f};
static const GLfloat light_dir[4] = {-1.0f, 1.0f, 1.0f, 0.0f}; /* upper left, w = 0 */
static const GLfloat no_specular[4] = {0.0f, 0.0f, 0.0f, 1.0f};

/* A point of the unit sphere at latitude lat and longitude lon (poles on the y axis).
 * On a unit sphere centred at the origin the outward normal is the point itself. */
static void sphere_vertex(double lat, double lon)
{
    double x = cos(lat) * sin(lon), y = sin(lat), z = cos(lat) * cos(lon);
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
}

/* The sphere as one quad strip per band of latitude, counter-clockwise from outside. */
static void draw_sphere(void)
{
    int i, j;
    for (i = 0; i < STACKS; i++) {
        double lat0 = PI * ((double)i / STACKS - 0.5), lat1 = PI * ((double)(i + 1) / STACKS - 0.5);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * j / SLICES;
            sphere_vertex(lat1, lon);
            sphere_vertex(lat0, lon);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const double znear = 2.0, top = znear * tan(30.0 * PI / 360.0); /* 30 degree view */
    int k;

    example_begin(COLUMNS * PANEL, ROWS * PANEL);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, znear, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* One white directional light (GL_LIGHT0's default diffuse colour is white), given in
     * eye coordinates. No specular reflection: the material's specular colour is black. */
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_SPECULAR, no_specular);
    /* GL's default global ambient light (0.2 grey) times an ambient colour equal to the base
     * colour keeps the rho_d = 0 sphere visible as a dim silhouette. */
    glMaterialfv(GL_FRONT, GL_AMBIENT, base_colour);

    glTranslatef(0.0f, 0.0f, -4.5f);
    for (k = 0; k < COLUMNS * ROWS; k++) {
        GLfloat diffuse[4];
        diffuse[0] = rho_d[k] * base_colour[0];
        diffuse[1] = rho_d[k] * base_colour[1];
        diffuse[2] = rho_d[k] * base_colour[2];
        diffuse[3] = 1.0f;
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
        /* Panels left to right, top row first. */
        glViewport((k % COLUMNS) * PANEL, (ROWS - 1 - k / COLUMNS) * PANEL, PANEL, PANEL);
        draw_sphere();
    }
    return example_end(argc, argv, "lecture_diffuse_sweep");
}
