/* glu_quadrics.c: the GLU quadrics on a 5 x 3 grid, lit by one directional light.
 * Top row, GLU_FILL with smooth normals: gluSphere, an open gluCylinder, a cone (a
 * cylinder with top radius 0), a gluDisk with a hole and a gluPartialDisk.
 * Middle row, outlines: GLU_LINE sphere and cylinder, GLU_SILHOUETTE truncated cone and
 * disk (only the outer edges) and a GLU_LINE partial disk.
 * Bottom row: a GLU_POINT sphere (2-pixel points), a sphere with GLU_FLAT normals (one
 * normal per facet), one with GLU_NONE (no normals at all, so the single glNormal3f
 * given before it lights every vertex alike), and GLU_INSIDE orientation on a cylinder
 * and a sphere, whose normals point inward. The quadric objects come from
 * gluNewQuadric and go back with gluDeleteQuadric. Space toggles the idle spin, 'w'
 * switches the top row to GLU_LINE and back, 'q' quits. */
#include <GL/glut.h>
#include <stdlib.h>

static GLUquadricObj *quad;
static float spin = 25.0f;
static int spinning = 1;
static int top_style = GLU_FILL;

static void set_colour(float r, float g, float b)
{
    GLfloat diffuse[4], ambient[4];
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    ambient[0] = r * 0.25f;
    ambient[1] = g * 0.25f;
    ambient[2] = b * 0.25f;
    ambient[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
}

/* Moves to grid cell (col, row); row 0 is the top row. */
static void cell(int col, int row)
{
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 16.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glTranslatef((col - 2) * 2.6f, (1 - row) * 3.1f, 0.0f);
}

/* Stands a cylinder (which GLU builds along +z) upright, tipped towards the viewer. */
static void stand_up(float height)
{
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, -height / 2);
}

static void tip_disk(void)
{
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
}

static void sphere_axis(void)
{
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
}

static void display(void)
{
    static const GLfloat light_pos[4] = {-1.0f, 0.8f, 0.5f, 0.0f};
    GLUquadricObj *points;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    /* Top row: filled, smooth normals, outside orientation. */
    gluQuadricDrawStyle(quad, top_style);
    gluQuadricNormals(quad, GLU_SMOOTH);
    gluQuadricOrientation(quad, GLU_OUTSIDE);
    set_colour(0.9f, 0.3f, 0.2f);
    cell(0, 0);
    sphere_axis();
    gluSphere(quad, 1.0, 24, 16);
    set_colour(0.9f, 0.7f, 0.2f);
    cell(1, 0);
    stand_up(1.8f);
    gluCylinder(quad, 0.7, 0.7, 1.8, 20, 4);
    set_colour(0.4f, 0.8f, 0.3f);
    cell(2, 0);
    stand_up(1.8f);
    gluCylinder(quad, 0.9, 0.0, 1.8, 20, 4);
    set_colour(0.3f, 0.6f, 0.9f);
    cell(3, 0);
    tip_disk();
    gluDisk(quad, 0.4, 1.1, 24, 3);
    set_colour(0.7f, 0.4f, 0.9f);
    cell(4, 0);
    tip_disk();
    gluPartialDisk(quad, 0.3, 1.1, 24, 3, 30.0, 270.0);

    /* Middle row: lines and silhouettes. */
    gluQuadricDrawStyle(quad, GLU_LINE);
    set_colour(1.0f, 0.5f, 0.4f);
    cell(0, 1);
    sphere_axis();
    gluSphere(quad, 1.0, 16, 10);
    set_colour(1.0f, 0.85f, 0.4f);
    cell(1, 1);
    stand_up(1.8f);
    gluCylinder(quad, 0.7, 0.7, 1.8, 12, 3);
    gluQuadricDrawStyle(quad, GLU_SILHOUETTE);
    set_colour(0.6f, 1.0f, 0.5f);
    cell(2, 1);
    stand_up(1.8f);
    gluCylinder(quad, 0.9, 0.4, 1.8, 12, 3);
    set_colour(0.5f, 0.8f, 1.0f);
    cell(3, 1);
    tip_disk();
    gluDisk(quad, 0.4, 1.1, 24, 3);
    gluQuadricDrawStyle(quad, GLU_LINE);
    set_colour(0.85f, 0.6f, 1.0f);
    cell(4, 1);
    tip_disk();
    gluPartialDisk(quad, 0.3, 1.1, 16, 3, 30.0, 270.0);

    /* Bottom row: points, normal modes and inside orientation. A second quadric
     * object, made and freed every frame, holds the point style. */
    points = gluNewQuadric();
    gluQuadricDrawStyle(points, GLU_POINT);
    set_colour(1.0f, 1.0f, 1.0f);
    glPointSize(2.0f);
    cell(0, 2);
    sphere_axis();
    gluSphere(points, 1.0, 20, 12);
    glPointSize(1.0f);
    gluDeleteQuadric(points);

    gluQuadricDrawStyle(quad, GLU_FILL);
    gluQuadricNormals(quad, GLU_FLAT);
    set_colour(0.9f, 0.5f, 0.3f);
    cell(1, 2);
    sphere_axis();
    gluSphere(quad, 1.0, 12, 8);

    gluQuadricNormals(quad, GLU_NONE);
    set_colour(0.3f, 0.8f, 0.6f);
    cell(2, 2);
    sphere_axis();
    glNormal3f(0.0f, 0.0f, 1.0f);
    gluSphere(quad, 1.0, 12, 8);

    gluQuadricNormals(quad, GLU_SMOOTH);
    gluQuadricOrientation(quad, GLU_INSIDE);
    set_colour(0.9f, 0.7f, 0.2f);
    cell(3, 2);
    stand_up(1.8f);
    gluCylinder(quad, 0.7, 0.7, 1.8, 20, 4);
    set_colour(1.0f, 0.6f, 0.3f);
    cell(4, 2);
    sphere_axis();
    gluSphere(quad, 1.0, 24, 16);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)w / (h > 0 ? h : 1), 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
}

static void idle(void)
{
    spin += 1.0f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case ' ':
        spinning = !spinning;
        glutIdleFunc(spinning ? idle : NULL);
        break;
    case 'w':
        top_style = top_style == GLU_FILL ? GLU_LINE : GLU_FILL;
        break;
    case 'q':
    case 27:
        gluDeleteQuadric(quad);
        exit(0);
    }
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    quad = gluNewQuadric();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("GLU quadrics");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
