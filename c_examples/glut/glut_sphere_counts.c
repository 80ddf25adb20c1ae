/* glut_sphere_counts.c: how the slice and stack counts of glutSolidSphere, glutSolidCone,
 * glutSolidCylinder and glutSolidTorus change the tessellation, and how GL_FLAT and
 * GL_SMOOTH shading show it. The window is cut into a 6 x 4 grid of viewports, each with
 * its own gluPerspective camera. The top two rows are flat shaded, the bottom two rows
 * repeat the same shapes smooth shaded: spheres from 3 x 2 up to 64 x 48, then cones,
 * cylinders and tori at a coarse and a fine count. Colours come from glColor3f through
 * GL_COLOR_MATERIAL; the white specular highlight shows the facets most clearly.
 * Space toggles the idle spin, 's' swaps the two shading modes and 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define COLUMNS 6
#define ROWS 4

static int win_w = 480, win_h = 360;
static float spin = 15.0f;
static int spinning = 1;
static int swapped = 0;

static const int sphere_counts[COLUMNS][2] = {
    {3, 2}, {5, 4}, {8, 6}, {16, 12}, {32, 24}, {64, 48},
};

static void draw_sphere(int col)
{
    glColor3f(0.85f, 0.35f, 0.2f);
    glutSolidSphere(1.0, sphere_counts[col][0], sphere_counts[col][1]);
}

/* Cones, cylinders and tori: a coarse and a fine version of each. */
static void draw_other(int col)
{
    switch (col) {
    case 0:
    case 1:
        glColor3f(0.3f, 0.75f, 0.3f);
        glTranslatef(0.0f, 0.0f, -0.7f);
        if (col == 0)
            glutSolidCone(0.9, 1.6, 5, 2);
        else
            glutSolidCone(0.9, 1.6, 32, 8);
        break;
    case 2:
    case 3:
        glColor3f(0.25f, 0.5f, 0.9f);
        glTranslatef(0.0f, 0.0f, -0.7f);
        if (col == 2)
            glutSolidCylinder(0.7, 1.4, 6, 1);
        else
            glutSolidCylinder(0.7, 1.4, 32, 4);
        break;
    default:
        glColor3f(0.85f, 0.75f, 0.2f);
        if (col == 4)
            glutSolidTorus(0.3, 0.7, 4, 6);
        else
            glutSolidTorus(0.3, 0.7, 16, 32);
        break;
    }
}

static void display(void)
{
    static const GLfloat light_pos[4] = {-1.0f, 1.0f, 1.5f, 0.0f};
    int cell_w = win_w >= COLUMNS ? win_w / COLUMNS : 1;
    int cell_h = win_h >= ROWS ? win_h / ROWS : 1;
    int row, col;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < ROWS; row++) {
        int flat = (row < 2) != swapped;
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        for (col = 0; col < COLUMNS; col++) {
            /* Row 0 is at the top of the window; viewports count from the bottom. */
            glViewport(col * cell_w, (ROWS - 1 - row) * cell_h, cell_w, cell_h);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            gluPerspective(32.0, (double)cell_w / cell_h, 1.0, 20.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            gluLookAt(0.0, 0.0, 5.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
            glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
            glRotatef(-65.0f, 1.0f, 0.0f, 0.0f);
            glRotatef(spin, 0.0f, 0.0f, 1.0f);
            if (row % 2 == 0)
                draw_sphere(col);
            else
                draw_other(col);
        }
    }

    /* A line between the flat and the smooth half, in window coordinates. */
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.6f, 0.6f, 0.7f);
    glBegin(GL_LINES);
    glVertex2i(0, win_h / 2);
    glVertex2i(win_w, win_h / 2);
    glEnd();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 0 ? h : 1;
}

static void idle(void)
{
    spin += 0.5f;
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
    case 's':
        swapped = !swapped;
        break;
    case 'q':
    case 27:
        exit(0);
    }
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.15f, 0.15f, 0.18f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("Slices and stacks");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
