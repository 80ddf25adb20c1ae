/* glut_rgb_cube.c: the classic first GLUT program with depth: a cube with a colour per
 * corner, smooth shaded, in a perspective set up by the reshape callback, turned by a
 * key (the arrow keys) and animated by an idle callback. Under litgl it runs headless:
 * `litgl render c_examples/glut/glut_rgb_cube.c` writes its first frame. */
#include <GL/glut.h>

static float angle = 30.0f;

static const GLfloat corners[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1},
};
static const int faces[6][4] = {
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5},
};

static void display(void)
{
    int f, v;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++)
        for (v = 0; v < 4; v++) {
            const GLfloat *c = corners[faces[f][v]];
            glColor3f((c[0] + 1) / 2, (c[1] + 1) / 2, (c[2] + 1) / 2);
            glVertex3fv(c);
        }
    glEnd();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    double aspect = (double)w / (h > 0 ? h : 1);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-aspect * 0.5, aspect * 0.5, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT)
        angle -= 10.0f;
    if (key == GLUT_KEY_RIGHT)
        angle += 10.0f;
    glutPostRedisplay();
}

static void idle(void)
{
    angle += 1.0f;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("RGB cube");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
