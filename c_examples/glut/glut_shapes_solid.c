/* glut_shapes_solid.c: every solid shape GLUT and freeglut can draw, laid out on a 5 x 3
 * grid and lit by two lights: sphere, cube, cone, cylinder, torus, the three tea-set
 * pieces, the five Platonic solids, the rhombic dodecahedron, a Sierpinski sponge and,
 * in the last cell, a coarse 8 x 5 sphere to compare with the 24 x 16 one.
 * Each cell has its own material (diffuse colour plus a white specular highlight); the
 * curved shapes use different slice and stack counts. gluPerspective is set in the
 * reshape callback and gluLookAt places the camera; GL_NORMALIZE keeps normals unit
 * length under glScalef. Space toggles the idle spin, 'l' switches the second light,
 * the arrow keys turn the shapes and 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define COLUMNS 5
#define ROWS 3

static float spin = 20.0f;
static float tilt = 20.0f;
static int spinning = 1;
static int light1_on = 1;

static const GLfloat colours[COLUMNS * ROWS][3] = {
    {0.9f, 0.2f, 0.2f}, {0.9f, 0.6f, 0.1f}, {0.8f, 0.8f, 0.2f}, {0.3f, 0.8f, 0.2f},
    {0.2f, 0.8f, 0.7f}, {0.2f, 0.5f, 0.9f}, {0.5f, 0.3f, 0.9f}, {0.8f, 0.3f, 0.8f},
    {0.9f, 0.4f, 0.5f}, {0.6f, 0.6f, 0.6f}, {0.7f, 0.5f, 0.3f}, {0.4f, 0.7f, 0.9f},
    {0.9f, 0.8f, 0.6f}, {0.5f, 0.9f, 0.5f}, {0.9f, 0.9f, 0.9f},
};

static void set_material(const GLfloat *diffuse)
{
    GLfloat ambient[4], spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    int i;
    for (i = 0; i < 3; i++)
        ambient[i] = diffuse[i] * 0.3f;
    ambient[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

/* Draws shape number `i`, each sized to fit in a cell about two units across. */
static void draw_shape(int i)
{
    static double sponge_offset[3] = {0.0, 0.0, 0.0};
    switch (i) {
    case 0:
        glutSolidSphere(0.9, 24, 16);
        break;
    case 1:
        glutSolidCube(1.3);
        break;
    case 2:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.8f);
        glutSolidCone(0.8, 1.6, 20, 6);
        break;
    case 3:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.8f);
        glutSolidCylinder(0.6, 1.6, 12, 3);
        break;
    case 4:
        glutSolidTorus(0.25, 0.65, 10, 24);
        break;
    case 5:
        glutSolidTeapot(0.7);
        break;
    case 6:
        glTranslatef(0.0f, -0.4f, 0.0f);
        glutSolidTeacup(1.2);
        break;
    case 7:
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.2f, -0.4f, 0.0f);
        glutSolidTeaspoon(4.0);
        break;
    case 8:
        glutSolidTetrahedron();
        break;
    case 9:
        glutSolidOctahedron();
        break;
    case 10:
        glScalef(0.5f, 0.5f, 0.5f);
        glutSolidDodecahedron();
        break;
    case 11:
        glutSolidIcosahedron();
        break;
    case 12:
        glutSolidRhombicDodecahedron();
        break;
    case 13:
        glutSolidSierpinskiSponge(3, sponge_offset, 1.0);
        break;
    default:
        glutSolidSphere(0.8, 8, 5);
        break;
    }
}

static void display(void)
{
    static const GLfloat light0_pos[4] = {-1.0f, 1.5f, 2.0f, 0.0f};
    static const GLfloat light1_pos[4] = {6.0f, -2.0f, 4.0f, 1.0f};
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 14.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* Lights are placed after the camera, so they stay fixed in the world. */
    glLightfv(GL_LIGHT0, GL_POSITION, light0_pos);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_pos);
    if (light1_on)
        glEnable(GL_LIGHT1);
    else
        glDisable(GL_LIGHT1);

    for (row = 0; row < ROWS; row++)
        for (col = 0; col < COLUMNS; col++) {
            int i = row * COLUMNS + col;
            glPushMatrix();
            glTranslatef((col - 2) * 2.5f, (1 - row) * 2.7f, 0.0f);
            glRotatef(tilt, 1.0f, 0.0f, 0.0f);
            glRotatef(spin, 0.0f, 1.0f, 0.0f);
            set_material(colours[i]);
            draw_shape(i);
            glPopMatrix();
        }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (h > 0 ? h : 1), 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

static void idle(void)
{
    spin += 0.5f;
    if (spin >= 360.0f)
        spin -= 360.0f;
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
    case 'l':
        light1_on = !light1_on;
        break;
    case 'q':
    case 27:
        exit(0);
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT)
        spin -= 5.0f;
    if (key == GLUT_KEY_RIGHT)
        spin += 5.0f;
    if (key == GLUT_KEY_UP)
        tilt -= 5.0f;
    if (key == GLUT_KEY_DOWN)
        tilt += 5.0f;
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat blue[4] = {0.3f, 0.35f, 0.6f, 1.0f};
    static const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};

    glClearColor(0.12f, 0.12f, 0.16f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, blue);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("Solid GLUT shapes");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
