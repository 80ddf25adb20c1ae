/* glut_wire_counts.c: what the slice, stack, side, ring and level counts of the glutWire*
 * shapes do, on a 6 x 5 grid of cells, each with its own glViewport and gluPerspective
 * and a label under the shape (glRasterPos2i + glutBitmapString under gluOrtho2D):
 *   - glutWireSphere at 3x2, 6x4, 12x8 and 24x16 slices x stacks, and 12x8 once more in
 *     two-pixel lines (glLineWidth(2));
 *   - glutWireCone at 4x1, 8x3 and 16x6, glutWireCylinder at 5x1, 10x4 and 20x8;
 *   - glutWireTorus at 3x4, 6x8 and 12x16 sides x rings;
 *   - glutWireSierpinskiSponge at levels 0 (a tetrahedron, in two-pixel lines) to 3;
 *   - glutWireTeapot, glutWireTeacup and glutWireTeaspoon, each at two sizes: their
 *     patch grids are fixed, so the smaller they are drawn the denser their lines;
 *   - glutWireCube, Tetrahedron, Octahedron, Dodecahedron (scaled by 0.6, its radius
 *     being sqrt(3)), Icosahedron and RhombicDodecahedron.
 * The lines are unlit, one colour per family, with the depth test on. The arrow keys turn
 * every shape, space toggles the idle spin and 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define COLUMNS 6
#define ROWS 5
#define CELLS (COLUMNS * ROWS)

static int win_w = 480, win_h = 360;
static float spin = 30.0f;
static float tilt = 20.0f;
static int spinning = 1;

static const char *const labels[CELLS] = {
    "sphere 3x2", "sphere 6x4", "sphere 12x8", "sphere 24x16", "12x8 width 2", "cone 4x1",
    "cone 8x3", "cone 16x6", "cylinder 5x1", "cylinder 10x4", "cylinder 20x8", "torus 3x4",
    "torus 6x8", "torus 12x16", "sponge 0 w2", "sponge 1", "sponge 2", "sponge 3",
    "teapot 0.55", "teapot 0.85", "teacup 1.0", "teacup 1.5", "teaspoon 2", "teaspoon 3",
    "cube", "tetrahedron", "octahedron", "dodecahedron", "icosahedron", "rhombic",
};

/* Stands a cone or cylinder (drawn along +z from z = 0) upright, centred. */
static void upright(double height)
{
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, (float)(-height / 2.0));
}

/* Draws shape `i` about two units across, and sets its colour. */
static void draw_shape(int i)
{
    static double origin[3] = {0.0, 0.0, 0.0};
    if (i < 5) {
        static const int counts[5][2] = {{3, 2}, {6, 4}, {12, 8}, {24, 16}, {12, 8}};
        glColor3f(0.4f, 0.8f, 1.0f);
        glutWireSphere(1.05, counts[i][0], counts[i][1]);
    } else if (i < 8) {
        static const int counts[3][2] = {{4, 1}, {8, 3}, {16, 6}};
        glColor3f(1.0f, 0.7f, 0.25f);
        upright(1.8);
        glutWireCone(0.95, 1.8, counts[i - 5][0], counts[i - 5][1]);
    } else if (i < 11) {
        static const int counts[3][2] = {{5, 1}, {10, 4}, {20, 8}};
        glColor3f(0.5f, 1.0f, 0.45f);
        upright(1.6);
        glutWireCylinder(0.8, 1.6, counts[i - 8][0], counts[i - 8][1]);
    } else if (i < 14) {
        static const int counts[3][2] = {{3, 4}, {6, 8}, {12, 16}};
        glColor3f(1.0f, 0.45f, 0.5f);
        glutWireTorus(0.32, 0.78, counts[i - 11][0], counts[i - 11][1]);
    } else if (i < 18) {
        glColor3f(1.0f, 1.0f, 0.4f);
        glTranslatef(0.0f, -0.15f, 0.0f);
        glutWireSierpinskiSponge(i - 14, origin, 1.2);
    } else if (i < 20) {
        glColor3f(0.8f, 0.6f, 1.0f);
        glutWireTeapot(i == 18 ? 0.55 : 0.85);
    } else if (i < 22) {
        glColor3f(0.4f, 1.0f, 0.9f);
        glTranslatef(0.0f, -0.3f, 0.0f);
        glutWireTeacup(i == 20 ? 1.0 : 1.5);
    } else if (i < 24) {
        glColor3f(1.0f, 0.6f, 0.9f);
        glRotatef(-20.0f, 0.0f, 0.0f, 1.0f);
        glTranslatef(i == 22 ? -0.3f : -0.7f, 0.0f, 0.0f);
        glutWireTeaspoon(i == 22 ? 2.0 : 3.0);
    } else {
        glColor3f(0.9f, 0.9f, 0.9f);
        switch (i) {
        case 24:
            glutWireCube(1.3);
            break;
        case 25:
            glScalef(1.1f, 1.1f, 1.1f);
            glutWireTetrahedron();
            break;
        case 26:
            glutWireOctahedron();
            break;
        case 27:
            glScalef(0.6f, 0.6f, 0.6f);
            glutWireDodecahedron();
            break;
        case 28:
            glutWireIcosahedron();
            break;
        default:
            glutWireRhombicDodecahedron();
            break;
        }
    }
}

static void draw_cell(int i)
{
    int cw = win_w / COLUMNS, ch = win_h / ROWS;
    int col = i % COLUMNS, row = i / COLUMNS;

    glViewport(col * cw, (ROWS - 1 - row) * ch, cw, ch);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (double)cw / (ch > 0 ? ch : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* Looking below the shape leaves a strip for the label. */
    gluLookAt(0.0, 0.0, 5.4, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    glLineWidth(i == 4 || i == 14 ? 2.0f : 1.0f);
    draw_shape(i);
    glLineWidth(1.0f);
}

/* The labels and the cell borders, one unit a pixel. */
static void draw_overlay(void)
{
    int cw = win_w / COLUMNS, ch = win_h / ROWS;
    int i;
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);

    glColor3f(0.25f, 0.25f, 0.35f);
    glBegin(GL_LINES);
    for (i = 1; i < COLUMNS; i++) {
        glVertex2f(i * cw + 0.5f, 0.0f);
        glVertex2f(i * cw + 0.5f, (float)win_h);
    }
    for (i = 1; i < ROWS; i++) {
        glVertex2f(0.0f, i * ch + 0.5f);
        glVertex2f((float)win_w, i * ch + 0.5f);
    }
    glEnd();

    glColor3f(0.85f, 0.85f, 0.85f);
    for (i = 0; i < CELLS; i++) {
        int col = i % COLUMNS, row = i / COLUMNS;
        glRasterPos2i(col * cw + 4, (ROWS - 1 - row) * ch + 4);
        glutBitmapString(GLUT_BITMAP_HELVETICA_10, (const unsigned char *)labels[i]);
    }
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < CELLS; i++)
        draw_cell(i);
    draw_overlay();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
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
    switch (key) {
    case GLUT_KEY_LEFT:
        spin -= 5.0f;
        break;
    case GLUT_KEY_RIGHT:
        spin += 5.0f;
        break;
    case GLUT_KEY_UP:
        tilt -= 5.0f;
        break;
    case GLUT_KEY_DOWN:
        tilt += 5.0f;
        break;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("Wire shapes at several counts");
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
