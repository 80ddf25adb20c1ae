/* lecture_newell_normals.c: face normals by Newell's method on an irregular, twisted prism
 * whose faces are not quite planar (the top ring is turned and bumped), flat shaded: each
 * face is lit with its one Newell normal, drawn as a yellow line from the face's centre. */
#include "example.h"
#include <math.h>

static const double PI = 3.14159265358979323846;

#define WIDTH 400
#define HEIGHT 300
#define SIDES 7
#define HALF_HEIGHT 0.8
#define TWIST (PI / 9.0)   /* the top ring is turned by 20 degrees: the sides bend */
#define NORMAL_LENGTH 0.5  /* of the drawn normals */

/* The radius of each corner of the cross-section, and a bump of each top corner. */
static const double radius[SIDES] = {1.0, 0.8, 1.1, 0.85, 1.05, 0.9, 0.95};
static const double bump[SIDES] = {0.15, -0.1, 0.05, 0.2, -0.15, 0.0, 0.1};
static const GLfloat light0_dir[4] = {-2.0f, 1.5f, 1.0f, 0.0f};
static const GLfloat light1_dir[4] = {2.0f, -0.5f, 1.0f, 0.0f};
static const GLfloat light1_colour[4] = {0.35f, 0.35f, 0.45f, 1.0f};
static const GLfloat colour[4] = {0.4f, 0.75f, 0.45f, 1.0f};

typedef struct { double x, y, z; } Vec3;

/* Newell's method: the normal of the polygon v[0], ..., v[n-1] is
 *   N.x = sum (y_i - y_j)(z_i + z_j),  N.y = sum (z_i - z_j)(x_i + x_j),
 *   N.z = sum (x_i - x_j)(y_i + y_j),  with j = (i + 1) mod n.
 * Each sum is twice the signed area of the polygon projected onto a coordinate plane (yz,
 * zx, xy), so for a planar polygon N is its normal, and for a non-planar one a sensible
 * average that uses every vertex, unlike the cross product of two edges, which depends on
 * the edges picked and fails when they are (nearly) parallel. Counter-clockwise vertices
 * (seen from outside) give the outward normal. It is normalized here. */
static Vec3 newell_normal(const Vec3 *v, int n)
{
    Vec3 N = {0.0, 0.0, 0.0};
    double len;
    int i;
    for (i = 0; i < n; i++) {
        const Vec3 *a = &v[i], *b = &v[(i + 1) % n];
        N.x += (a->y - b->y) * (a->z + b->z);
        N.y += (a->z - b->z) * (a->x + b->x);
        N.z += (a->x - b->x) * (a->y + b->y);
    }
    len = sqrt(N.x * N.x + N.y * N.y + N.z * N.z);
    N.x /= len;
    N.y /= len;
    N.z /= len;
    return N;
}

/* Draws one face with its Newell normal (as a triangle fan around its centre, which works
 * for non-convex faces too), and returns the centre and the normal for the marker lines. */
static void draw_face(const Vec3 *v, int n, Vec3 *centre, Vec3 *normal)
{
    int i;
    *normal = newell_normal(v, n);
    centre->x = centre->y = centre->z = 0.0;
    for (i = 0; i < n; i++) {
        centre->x += v[i].x / n;
        centre->y += v[i].y / n;
        centre->z += v[i].z / n;
    }
    glNormal3d(normal->x, normal->y, normal->z); /* one normal for the whole face */
    glBegin(GL_TRIANGLE_FAN);
    glVertex3d(centre->x, centre->y, centre->z);
    for (i = 0; i <= n; i++)
        glVertex3d(v[i % n].x, v[i % n].y, v[i % n].z);
    glEnd();
}

int main(int argc, char **argv)
{
    const double aspect = (double)WIDTH / HEIGHT, znear = 2.0, top = znear * tan(30.0 * PI / 360.0);
    Vec3 bottom[SIDES], upper[SIDES], face[SIDES], centres[SIDES + 2], normals[SIDES + 2];
    int i;

    /* The corners, counter-clockwise seen from above (+y). */
    for (i = 0; i < SIDES; i++) {
        double a = 2.0 * PI * i / SIDES;
        bottom[i].x = radius[i] * cos(a);
        bottom[i].y = -HALF_HEIGHT;
        bottom[i].z = -radius[i] * sin(a);
        upper[i].x = 0.8 * radius[i] * cos(a + TWIST);
        upper[i].y = HALF_HEIGHT + bump[i];
        upper[i].z = -0.8 * radius[i] * sin(a + TWIST);
    }

    example_begin(WIDTH, HEIGHT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-top * aspect, top * aspect, -top, top, znear, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* A key light and a dim bluish fill light, so that every visible face reads. */
    glLightfv(GL_LIGHT0, GL_POSITION, light0_dir);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_dir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_colour);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colour);

    glTranslatef(0.0f, 0.0f, -6.5f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);

    for (i = 0; i < SIDES; i++) { /* the sides: bottom edge, then up and back along the top */
        Vec3 quad[4];
        quad[0] = bottom[i];
        quad[1] = bottom[(i + 1) % SIDES];
        quad[2] = upper[(i + 1) % SIDES];
        quad[3] = upper[i];
        draw_face(quad, 4, &centres[i], &normals[i]);
    }
    draw_face(upper, SIDES, &centres[SIDES], &normals[SIDES]); /* the top: counter-clockwise */
    for (i = 0; i < SIDES; i++)
        face[i] = bottom[SIDES - 1 - i]; /* the bottom, seen from below, is the other way round */
    draw_face(face, SIDES, &centres[SIDES + 1], &normals[SIDES + 1]);

    /* The normals, unlit; the depth test hides those of faces at the back. */
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 0.9f, 0.2f);
    glBegin(GL_LINES);
    for (i = 0; i < SIDES + 2; i++) {
        glVertex3d(centres[i].x, centres[i].y, centres[i].z);
        glVertex3d(centres[i].x + NORMAL_LENGTH * normals[i].x, centres[i].y + NORMAL_LENGTH * normals[i].y,
                   centres[i].z + NORMAL_LENGTH * normals[i].z);
    }
    glEnd();
    return example_end(argc, argv, "lecture_newell_normals");
}
