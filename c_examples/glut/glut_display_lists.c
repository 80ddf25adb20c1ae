/* glut_display_lists.c: the lecture habit of building every object once into a display
 * list at start-up (glGenLists, glNewList, glEndList) and calling the lists each frame:
 * lit GLUT and GLU shapes, a colour-per-vertex quad floor, a list that calls other
 * lists, and a text label compiled with glutBitmapString. */
#include <GL/freeglut.h>
#include <stdlib.h>

static GLuint shapes, floor_list, scene, label;
static float spin = 20.0f;

static void build_lists(void)
{
    static const GLfloat red[4] = {0.9f, 0.2f, 0.2f, 1.0f};
    static const GLfloat gold[4] = {0.9f, 0.7f, 0.2f, 1.0f};
    static const GLfloat blue[4] = {0.2f, 0.4f, 0.9f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLUquadric *q = gluNewQuadric();
    int i, j;

    shapes = glGenLists(4);
    glNewList(shapes, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glutSolidTorus(0.25, 0.6, 16, 32);
    glEndList();

    glNewList(shapes + 1, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    glFrontFace(GL_CW);
    glutSolidTeapot(0.6);
    glFrontFace(GL_CCW);
    glEndList();

    glNewList(shapes + 2, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluSphere(q, 0.55, 20, 14);
    glTranslatef(0.0f, 0.0f, -0.2f);
    gluCylinder(q, 0.3, 0.0, 0.4, 12, 2);
    glEndList();

    glNewList(shapes + 3, GL_COMPILE);
    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.9f, 0.9f);
    glutWireCube(1.1);
    glEnable(GL_LIGHTING);
    glEndList();
    gluDeleteQuadric(q);

    floor_list = glGenLists(1);
    glNewList(floor_list, GL_COMPILE);
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    for (i = -4; i < 4; i++)
        for (j = -4; j < 4; j++) {
            float c = ((i + j) & 1) ? 0.35f : 0.6f;
            glColor3f(c, c * 0.9f, c * 0.7f);
            glVertex3f((float)i, -1.0f, (float)j);
            glColor3f(c * 0.7f, c, c * 0.9f);
            glVertex3f((float)i, -1.0f, (float)(j + 1));
            glVertex3f((float)(i + 1), -1.0f, (float)(j + 1));
            glColor3f(c, c, c);
            glVertex3f((float)(i + 1), -1.0f, (float)j);
        }
    glEnd();
    glEnable(GL_LIGHTING);
    glEndList();

    /* A list that calls the others. */
    scene = glGenLists(1);
    glNewList(scene, GL_COMPILE);
    glCallList(floor_list);
    for (i = 0; i < 4; i++) {
        glPushMatrix();
        glTranslatef(-2.4f + 1.6f * (float)i, 0.0f, 0.0f);
        glRotatef(spin, 0.0f, 1.0f, 0.0f);
        glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
        glCallList(shapes + (GLuint)i);
        glPopMatrix();
    }
    glEndList();

    label = glGenLists(1);
    glNewList(label, GL_COMPILE);
    glColor3f(1.0f, 1.0f, 0.6f);
    glRasterPos2i(10, 12);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"four objects, five display lists");
    glEndList();
}

static void display(void)
{
    static const GLfloat light_pos[4] = {2.0f, 4.0f, 3.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 1.6, 5.5, 0.0, -0.2, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glCallList(scene);

    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, glutGet(GLUT_WINDOW_WIDTH), 0.0, glutGet(GLUT_WINDOW_HEIGHT));
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glCallList(label);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)(h > 0 ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27 || key == 'q')
        exit(0);
}

static void idle(void)
{
    /* The scene list was compiled with the spin of start-up; rebuild it to animate. */
    spin += 2.0f;
    glDeleteLists(scene, 1);
    scene = glGenLists(1);
    glNewList(scene, GL_COMPILE);
    glCallList(floor_list);
    {
        int i;
        for (i = 0; i < 4; i++) {
            glPushMatrix();
            glTranslatef(-2.4f + 1.6f * (float)i, 0.0f, 0.0f);
            glRotatef(spin, 0.0f, 1.0f, 0.0f);
            glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
            glCallList(shapes + (GLuint)i);
            glPopMatrix();
        }
    }
    glEndList();
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 240);
    glutCreateWindow("display lists");
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glClearColor(0.12f, 0.12f, 0.18f, 1.0f);
    build_lists();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
