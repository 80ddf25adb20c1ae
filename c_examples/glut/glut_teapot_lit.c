/* glut_teapot_lit.c: the classic lit teapot. glutSolidTeapot(1.0) in a red plastic
 * material with a white specular highlight (GL_SPECULAR, GL_SHININESS), lit by a
 * positional light (w = 1) with a local viewer, smooth shaded; beside it a smaller
 * glutWireTeapot lit by the same light in a blue material, so its lines darken where
 * they face away. The reshape callback keeps gluPerspective aspect-correct; gluLookAt
 * places the camera. The arrow keys turn both teapots, 'h' toggles the highlight,
 * space toggles the idle spin and 'q' quits. */
#include <GL/glut.h>
#include <stdlib.h>

static float spin = -30.0f;
static float tilt = 15.0f;
static int spinning = 1;
static int highlight = 1;

static void set_material(const GLfloat *ambient, const GLfloat *diffuse, float shininess)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, highlight ? white : black);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void display(void)
{
    static const GLfloat light_pos[4] = {-1.5f, 2.5f, 7.0f, 1.0f};
    static const GLfloat red_ambient[4] = {0.2f, 0.03f, 0.03f, 1.0f};
    static const GLfloat red_diffuse[4] = {0.75f, 0.1f, 0.1f, 1.0f};
    static const GLfloat blue_ambient[4] = {0.05f, 0.05f, 0.2f, 1.0f};
    static const GLfloat blue_diffuse[4] = {0.3f, 0.5f, 1.0f, 1.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.3, 1.5, 6.0, 0.3, 0.1, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    glPushMatrix();
    glTranslatef(-1.0f, 0.0f, 0.0f);
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(spin, 0.0f, 1.0f, 0.0f);
    set_material(red_ambient, red_diffuse, 25.0f);
    glutSolidTeapot(1.0);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.9f, 0.2f, -0.5f);
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(-spin, 0.0f, 1.0f, 0.0f);
    set_material(blue_ambient, blue_diffuse, 20.0f);
    glutWireTeapot(0.6);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (h > 0 ? h : 1), 1.0, 30.0);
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
    case 'h':
        highlight = !highlight;
        break;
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
    static const GLfloat dim[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("Lit teapot");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
