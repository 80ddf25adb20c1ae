/* lecture_spotlight.c: a spotlight shines only inside a cone around its direction d, here
 * {2, 1, -4}, of half-angle GL_SPOT_CUTOFF = 45 degrees. Inside the cone its intensity
 * falls off as (cos beta)^GL_SPOT_EXPONENT, beta the angle from d, here with exponent 4.
 * It shines down obliquely on a finely tessellated floor (lighting is evaluated at the
 * vertices, so a coarse floor would blur the cone's edge): the pool of light is an
 * ellipse, bright near the light with a sharp edge, fading where the cone grazes the floor.
 * The yellow dot and line mark the light and its direction. */
#include "example.h"
#include <math.h>

#define WIDTH 400
#define HEIGHT 300
#define FLOOR_HALF_X 4.0f   /* the floor is z = 0, |x| <= 4, |y| <= 3 (world z is up) */
#define FLOOR_HALF_Y 3.0f
#define FLOOR_STEP 0.05f    /* side of the floor's quads */

static const GLfloat spot_position[4] = {-1.6f, -1.2f, 1.2f, 1.0f}; /* a spotlight is positional */
static const GLfloat spot_direction[3] = {2.0f, 1.0f, -4.0f};
static const GLfloat spot_cutoff = 45.0f;
static const GLfloat spot_exponent = 4.0f;
static const GLfloat floor_colour[4] = {0.8f, 0.8f, 0.8f, 1.0f};
static const GLfloat global_ambient[4] = {0.3f, 0.3f, 0.3f, 1.0f}; /* shows the floor */

/* The viewing transformation of a camera at eye looking at centre, with up roughly up:
 * rotate the world so that the view direction becomes -z and up becomes +y, after moving
 * the eye to the origin. */
static void look_at(const double eye[3], const double centre[3], const double up[3])
{
    double f[3], s[3], u[3], len;
    GLdouble m[16] = {0};
    int i;
    for (i = 0; i < 3; i++)
        f[i] = centre[i] - eye[i];
    len = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++)
        f[i] /= len;
    s[0] = f[1] * up[2] - f[2] * up[1]; /* s = f x up: the camera's right */
    s[1] = f[2] * up[0] - f[0] * up[2];
    s[2] = f[0] * up[1] - f[1] * up[0];
    len = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (i = 0; i < 3; i++)
        s[i] /= len;
    u[0] = s[1] * f[2] - s[2] * f[1]; /* u = s x f: the camera's true up */
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    for (i = 0; i < 3; i++) { /* rows s, u, -f; OpenGL matrices are column-major */
        m[4 * i + 0] = s[i];
        m[4 * i + 1] = u[i];
        m[4 * i + 2] = -f[i];
    }
    m[15] = 1.0;
    glMultMatrixd(m);
    glTranslated(-eye[0], -eye[1], -eye[2]);
}

/* The floor: one quad strip per row of quads, all with the normal +z. */
static void draw_floor(void)
{
    int nx = (int)(2.0f * FLOOR_HALF_X / FLOOR_STEP), ny = (int)(2.0f * FLOOR_HALF_Y / FLOOR_STEP);
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < ny; j++) {
        GLfloat y0 = -FLOOR_HALF_Y + j * FLOOR_STEP, y1 = y0 + FLOOR_STEP;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= nx; i++) {
            GLfloat x = -FLOOR_HALF_X + i * FLOOR_STEP;
            glVertex3f(x, y1, 0.0f);
            glVertex3f(x, y0, 0.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const double eye[3] = {-1.0, -6.5, 5.0}, centre[3] = {0.3, -0.4, 0.0}, up[3] = {0, 0, 1};
    const double aspect = (double)WIDTH / HEIGHT, znear = 1.0, top = 0.36; /* ~40 degrees */
    /* The marker line follows the spot direction down to the floor (z = 0). */
    const float axis_length = -spot_position[2] / spot_direction[2];

    example_begin(WIDTH, HEIGHT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    look_at(eye, centre, up);

    /* Position and direction are given after the camera, so they are in world coordinates
     * (GL transforms both by the modelview matrix when they are set). */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, spot_position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_direction);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, spot_cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, spot_exponent);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_colour);
    draw_floor();

    /* The marker of the light, unlit. */
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.9f, 0.2f);
    glBegin(GL_LINES);
    glVertex3fv(spot_position);
    glVertex3f(spot_position[0] + axis_length * spot_direction[0],
               spot_position[1] + axis_length * spot_direction[1],
               spot_position[2] + axis_length * spot_direction[2]);
    glEnd();
    glPointSize(7.0f);
    glBegin(GL_POINTS);
    glVertex3fv(spot_position);
    glEnd();

    return example_end(argc, argv, "lecture_spotlight");
}
