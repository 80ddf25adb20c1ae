/* glut_hidden_line.c: the classic hidden-line trick, wireframe over a solid. A lit
 * torus, teapot and sphere are drawn filled, then their edges are drawn again in black
 * with lighting off, so the depth test hides the lines at the back. The window is split
 * with glViewport into three panels that differ only in glPolygonOffset:
 *   - left, no offset: the lines and the faces share their depth, so the lines z-fight
 *     with the fill and break up into dashes;
 *   - middle, glEnable(GL_POLYGON_OFFSET_FILL) + glPolygonOffset(1, 1) while the solid
 *     is drawn pushes the fill back, and the glutWire* lines come out clean;
 *   - right, the lines pulled forward instead: glEnable(GL_POLYGON_OFFSET_LINE) +
 *     glPolygonOffset(-1, -1) with glPolygonMode(GL_FRONT_AND_BACK, GL_LINE) and the
 *     glutSolid* shapes drawn again (the offset applies to polygons drawn as lines, never
 *     to GL_LINES, so glutWire* cannot be used here), which shows their triangle edges.
 *     Back faces are culled in that pass (glutSolidTeapot winds its faces clockwise,
 *     hence glFrontFace(GL_CW) around it): the offset of the zero-area triangles at the
 *     sphere's poles is undefined, and in some GLs it pulls the far pole's edges through.
 * Each panel is labelled with glRasterPos2i + glutBitmapString under gluOrtho2D.
 * The arrow keys turn the shapes, space toggles the idle spin and 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define PANELS 3

static int win_w = 480, win_h = 360;
static float spin = 30.0f;
static float tilt = 25.0f;
static int spinning = 1;

static const char *const labels[PANELS] = {
    "no offset", "FILL offset 1, 1", "LINE offset -1, -1",
};

static void set_material(float r, float g, float b)
{
    static const GLfloat white[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    GLfloat diffuse[4];
    GLfloat ambient[4];
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    ambient[0] = 0.3f * r;
    ambient[1] = 0.3f * g;
    ambient[2] = 0.3f * b;
    ambient[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

/* Places shape `i` (0 torus, 1 teapot, 2 sphere) in its row of the panel. */
static void place(int i)
{
    glTranslatef(0.0f, 1.95f - 2.05f * i, 0.0f);
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
}

static void solid_shape(int i)
{
    if (i == 0)
        glutSolidTorus(0.28, 0.62, 8, 18);
    else if (i == 1)
        glutSolidTeapot(0.72);
    else
        glutSolidSphere(0.8, 14, 10);
}

static void wire_shape(int i)
{
    if (i == 0)
        glutWireTorus(0.28, 0.62, 8, 18);
    else if (i == 1)
        glutWireTeapot(0.72);
    else
        glutWireSphere(0.8, 14, 10);
}

static void draw_panel(int panel)
{
    static const GLfloat light_dir[4] = {-1.0f, 1.5f, 2.0f, 0.0f};
    static const GLfloat colours[3][3] = {
        {1.0f, 0.75f, 0.35f}, {0.55f, 0.8f, 1.0f}, {0.6f, 1.0f, 0.6f},
    };
    int i;

    glViewport(panel * win_w / PANELS, 0, win_w / PANELS, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (double)(win_w / PANELS) / (win_h > 0 ? win_h : 1), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 12.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);

    /* Pass 1: the lit solids, pushed back in the middle panel. */
    glEnable(GL_LIGHTING);
    if (panel == 1) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
    }
    for (i = 0; i < 3; i++) {
        glPushMatrix();
        place(i);
        set_material(colours[i][0], colours[i][1], colours[i][2]);
        solid_shape(i);
        glPopMatrix();
    }
    glDisable(GL_POLYGON_OFFSET_FILL);

    /* Pass 2: the same shapes as black lines, unlit. */
    glDisable(GL_LIGHTING);
    glColor3f(0.0f, 0.0f, 0.0f);
    if (panel == 2) {
        glEnable(GL_POLYGON_OFFSET_LINE);
        glPolygonOffset(-1.0f, -1.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnable(GL_CULL_FACE);
    }
    for (i = 0; i < 3; i++) {
        glPushMatrix();
        place(i);
        if (panel == 2) {
            /* freeglut's teapot winds its front faces clockwise */
            glFrontFace(i == 1 ? GL_CW : GL_CCW);
            solid_shape(i);
            glFrontFace(GL_CCW);
        } else
            wire_shape(i);
        glPopMatrix();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_CULL_FACE);
}

/* The panel labels and the lines between the panels, one unit a pixel. */
static void draw_overlay(void)
{
    int p;
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);

    glColor3f(0.35f, 0.35f, 0.45f);
    glBegin(GL_LINES);
    for (p = 1; p < PANELS; p++) {
        glVertex2f(p * win_w / PANELS + 0.5f, 0.0f);
        glVertex2f(p * win_w / PANELS + 0.5f, (float)win_h);
    }
    glEnd();

    glColor3f(1.0f, 1.0f, 1.0f);
    for (p = 0; p < PANELS; p++) {
        glRasterPos2i(p * win_w / PANELS + 8, win_h - 16);
        glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)labels[p]);
    }
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    int p;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (p = 0; p < PANELS; p++)
        draw_panel(p);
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

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.18f, 0.2f, 0.26f, 1.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("Hidden lines with glPolygonOffset");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
