/* lecture_colored_light.c: a light source has three colours, one per term of the lighting
 * model. Here the ambient part is blue {0.2, 0.4, 0.6}, the diffuse part yellowish
 * {0.8, 0.9, 0.5} and the specular part pinkish {1, 0.8, 1}; the light is positional, at
 * (3, 6, 5) in world coordinates. On a white-ish sphere each term shows in its own colour:
 * the side turned away from the light is ambient blue, the lit side is diffuse yellow plus
 * blue, and the highlight is pink-white. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define WIDTH 320
#define HEIGHT 240
#define SLICES 64
#define STACKS 40

/* The light of the lecture. */
static const GLfloat light_ambient[4] = {0.2f, 0.4f, 0.6f, 1.0f};
static const GLfloat light_diffuse[4] = {0.8f, 0.9f, 0.5f, 1.0f};
static const GLfloat light_specular[4] = {1.0f, 0.8f, 1.0f, 1.0f};
static const GLfloat light_position[4] = {3.0f, 6.0f, 5.0f, 1.0f}; /* w = 1: positional */

/* A white-ish, somewhat shiny material, so the surface shows the light's colours. */
static const GLfloat material_colour[4] = {0.9f, 0.9f, 0.9f, 1.0f};
static const GLfloat material_specular[4] = {1.0f, 1.0f, 1.0f, 1.0f};
static const GLfloat material_shininess = 40.0f;
static const GLfloat no_global_ambient[4] = {0.0f, 0.0f, 0.0f, 1.0f};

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

int main(int argc, char **argv)
{
    const double aspect = (double)WIDTH / HEIGHT, znear = 2.0;
    const double top = znear * tan(35.0 * PI / 360.0); /* 35 degree vertical view */

    example_begin(WIDTH, HEIGHT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 20.0);

    /* The camera first: 4.5 units back, looking slightly down at the origin from a point
     * 40 degrees to the left of the light, so the light comes from the right and the side
     * it cannot reach faces the viewer too. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);

    /* GL_POSITION is transformed by the current modelview, so a light given after the
     * camera transformation stays put in world coordinates. The global ambient light is
     * switched off so that all the ambient light comes from this light. */
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_global_ambient);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, material_colour);
    glMaterialfv(GL_FRONT, GL_SPECULAR, material_specular);
    glMaterialf(GL_FRONT, GL_SHININESS, material_shininess);

    draw_sphere();

    return example_end(argc, argv, "lecture_colored_light");
}
