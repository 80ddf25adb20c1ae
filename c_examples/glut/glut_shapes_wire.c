/* glut_shapes_wire.c: the wireframe twin of glut_shapes_solid.c: every glutWire* shape
 * on the same 5 x 3 grid, drawn unlit as one-pixel coloured lines (glColor3f per cell,
 * no depth test, so every edge shows). The curved shapes use different slice and stack
 * counts, which the wireframe makes easy to count. gluPerspective is set in the reshape
 * callback and gluLookAt places the camera. Space toggles the idle spin, the arrow keys
 * turn the shapes, 'w' toggles two-pixel lines and 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define COLUMNS 5
#define ROWS 3

static float spin = 20.0f;
static float tilt = 20.0f;
static int spinning = 1;
static int wide = 0;

static const GLfloat colours[COLUMNS * ROWS][3] = {
    {1.0f, 0.3f, 0.3f}, {1.0f, 0.7f, 0.2f}, {1.0f, 1.0f, 0.3f}, {0.4f, 1.0f, 0.3f},
    {0.3f, 1.0f, 0.9f}, {0.4f, 0.7f, 1.0f}, {0.7f, 0.5f, 1.0f}, {1.0f, 0.4f, 1.0f},
    {1.0f, 0.5f, 0.6f}, {0.8f, 0.8f, 0.8f}, {0.9f, 0.6f, 0.4f}, {0.5f, 0.8f, 1.0f},
    {1.0f, 0.9f, 0.7f}, {0.6f, 1.0f, 0.6f}, {1.0f, 1.0f, 1.0f},
};

/* Draws shape number `i`, each sized to fit in a cell about two units across. */
static void draw_shape(int i)
{
    static double sponge_offset[3] = {0.0, 0.0, 0.0};
    switch (i) {
    case 0:
        glutWireSphere(0.9, 16, 12);
        break;
    case 1:
        glutWireCube(1.3);
        break;
    case 2:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.8f);
        glutWireCone(0.8, 1.6, 12, 4);
        break;
    case 3:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.8f);
        glutWireCylinder(0.6, 1.6, 10, 3);
        break;
    case 4:
        glutWireTorus(0.25, 0.65, 8, 16);
        break;
    case 5:
        glutWireTeapot(0.7);
        break;
    case 6:
        glTranslatef(0.0f, -0.4f, 0.0f);
        glutWireTeacup(1.2);
        break;
    case 7:
        glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(0.2f, -0.4f, 0.0f);
        glutWireTeaspoon(4.0);
        break;
    case 8:
        glutWireTetrahedron();
        break;
    case 9:
        glutWireOctahedron();
        break;
    case 10:
        glScalef(0.5f, 0.5f, 0.5f);
        glutWireDodecahedron();
        break;
    case 11:
        glutWireIcosahedron();
        break;
    case 12:
        glutWireRhombicDodecahedron();
        break;
    case 13:
        glutWireSierpinskiSponge(2, sponge_offset, 1.0);
        break;
    default:
        glutWireSphere(0.8, 6, 4);
        break;
    }
}

static void display(void)
{
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 14.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLineWidth(wide ? 2.0f : 1.0f);

    for (row = 0; row < ROWS; row++)
        for (col = 0; col < COLUMNS; col++) {
            int i = row * COLUMNS + col;
            glPushMatrix();
            glTranslatef((col - 2) * 2.5f, (1 - row) * 2.7f, 0.0f);
            glRotatef(tilt, 1.0f, 0.0f, 0.0f);
            glRotatef(spin, 0.0f, 1.0f, 0.0f);
            glColor3fv(colours[i]);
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
    case 'w':
        wide = !wide;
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

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(480, 360);
    glutCreateWindow("Wireframe GLUT shapes");
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
