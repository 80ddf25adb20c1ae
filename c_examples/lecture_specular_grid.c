/* lecture_specular_grid.c: the Phong specular term rho_s * I_s * max(0, r . v)^f on a grid
 * of spheres. Rows (top to bottom): specular coefficient rho_s = 0.25, 0.5, 0.75, which sets
 * how bright the highlight is. Columns (left to right): shininess f = 3, 6, 9, 25, 200,
 * which sets how tight it is: a large f makes a small, mirror-like highlight. GL caps
 * GL_SHININESS at 128, so the f = 200 column is refused and drawn with 128 instead. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define COLUMNS 5
#define ROWS 3
#define PANEL 112
#define SLICES 48
#define STACKS 32
#define MAX_SHININESS 128.0f /* the largest GL_SHININESS that GL 1.x accepts */

static const GLfloat rho_s[ROWS] = {0.25f, 0.5f, 0.75f};
static const GLfloat shininess[COLUMNS] = {3.0f, 6.0f, 9.0f, 25.0f, 200.0f};
static const GLfloat diffuse[4] = {0.55f, 0.1f, 0.1f, 1.0f};
static const GLfloat ambient[4] = {0.55f, 0.1f, 0.1f, 1.0f};
static const GLfloat light_dir[4] = {-1.0f, 1.0f, 1.0f, 0.0f}; /* upper left, w = 0 */

/* A point of the unit sphere (poles on the y axis); its normal is the point itself. */
static void sphere_vertex(double lat, double lon)
{
    double x = cos(lat) * sin(lon), y = sin(lat), z = cos(lat) * cos(lon);
    glNormal3d(x, y, z);
    glVertex3d(x, y, z);
}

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

/* Sets the shininess exponent f. GL refuses f outside [0, 128] with GL_INVALID_VALUE and
 * leaves the material unchanged; then the largest legal exponent is used instead. */
static void set_shininess(GLfloat f)
{
    while (glGetError() != GL_NO_ERROR) {
    } /* start from a clean error state */
    glMaterialf(GL_FRONT, GL_SHININESS, f);
    if (glGetError() == GL_INVALID_VALUE) {
        printf("GL_SHININESS %g is above GL's limit: GL_INVALID_VALUE, drawing with %g\n",
               (double)f, (double)MAX_SHININESS);
        glMaterialf(GL_FRONT, GL_SHININESS, MAX_SHININESS);
    }
}

int main(int argc, char **argv)
{
    const double znear = 2.0, top = znear * tan(30.0 * PI / 360.0); /* 30 degree view */
    int row, column;

    example_begin(COLUMNS * PANEL, ROWS * PANEL);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top, top, -top, top, znear, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* One white directional light (GL_LIGHT0 defaults to white diffuse and specular). */
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);

    glTranslatef(0.0f, 0.0f, -4.5f);
    for (column = 0; column < COLUMNS; column++) {
        set_shininess(shininess[column]);
        for (row = 0; row < ROWS; row++) {
            /* A grey specular colour: the highlight takes the colour of the light. */
            GLfloat specular[4];
            specular[0] = specular[1] = specular[2] = rho_s[row];
            specular[3] = 1.0f;
            glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
            glViewport(column * PANEL, (ROWS - 1 - row) * PANEL, PANEL, PANEL);
            draw_sphere();
        }
    }
    return example_end(argc, argv, "lecture_specular_grid");
}
