/* glut_two_sided_culling.c: two-sided lighting and face culling on an open tube. The
 * window is split with glViewport into four views of the same scene: a gluCylinder
 * without caps, seen from above so its inside shows, standing on a floor of 40 x 40
 * small quads lit by a spotlight (GL_SPOT_CUTOFF, GL_SPOT_EXPONENT, GL_SPOT_DIRECTION)
 * plus a dim directional fill light. The tube has an orange front (outside) material
 * and a blue back (inside) material.
 *   top left:     one-sided lighting: the inside gets the front material and the
 *                 outward normals, so it stays dark;
 *   top right:    GL_LIGHT_MODEL_TWO_SIDE: the inside gets the back material and the
 *                 reversed normals;
 *   bottom left:  two-sided, glEnable(GL_CULL_FACE) with glCullFace(GL_BACK): the
 *                 inside is gone and the floor shows through the tube;
 *   bottom right: two-sided, glCullFace(GL_FRONT) on the tube: only the inside is left.
 * The floor faces up (counter-clockwise seen from above), so back-face culling keeps it.
 * The arrow keys move the spotlight, space toggles the idle orbit, 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>

#define FLOOR_QUADS 64

static GLUquadricObj *tube;
static int win_w = 400, win_h = 300;
static float orbit = 20.0f;
static float spot_x = 0.6f, spot_z = 0.3f;
static int orbiting = 1;

static void floor_quads(void)
{
    static const GLfloat grey[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const float size = 6.4f, step = size / FLOOR_QUADS;
    int i, j;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    for (i = 0; i < FLOOR_QUADS; i++)
        for (j = 0; j < FLOOR_QUADS; j++) {
            float x = -size / 2 + i * step, z = -size / 2 + j * step;
            glVertex3f(x, 0.0f, z);
            glVertex3f(x, 0.0f, z + step);
            glVertex3f(x + step, 0.0f, z + step);
            glVertex3f(x + step, 0.0f, z);
        }
    glEnd();
}

static void draw_tube(void)
{
    static const GLfloat orange[4] = {0.95f, 0.55f, 0.15f, 1.0f};
    static const GLfloat blue[4] = {0.3f, 0.55f, 1.0f, 1.0f};
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, blue);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glPushMatrix();
    /* Slightly above the floor, so the bottom rim never ties with it in depth. */
    glTranslatef(0.0f, 0.05f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    gluCylinder(tube, 1.0, 1.0, 1.6, 32, 4);
    glPopMatrix();
}

static void label(const char *s, int w, int h)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(6, h - 16);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)s);
    glColor3f(0.5f, 0.5f, 0.6f);
    glBegin(GL_LINE_LOOP);
    glVertex2i(0, 0);
    glVertex2i(w - 1, 0);
    glVertex2i(w - 1, h - 1);
    glVertex2i(0, h - 1);
    glEnd();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}

/* One quarter of the window: view 0..3 is top left, top right, bottom left, bottom right. */
static void draw_view(int view, int x, int y, int w, int h)
{
    static const char *const names[4] = {
        "one-sided", "two-sided", "two-sided, cull back", "two-sided, cull front",
    };
    static const GLfloat down[3] = {0.0f, -1.0f, 0.0f};
    static const GLfloat fill_dir[4] = {-0.8f, 0.5f, 1.0f, 0.0f};
    GLfloat spot_pos[4];

    spot_pos[0] = spot_x;
    spot_pos[1] = 5.0f;
    spot_pos[2] = spot_z;
    spot_pos[3] = 1.0f;

    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 4.0, 6.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
    glRotatef(orbit, 0.0f, 1.0f, 0.0f);

    /* Positions and directions go through the modelview matrix current right now. */
    glLightfv(GL_LIGHT0, GL_POSITION, spot_pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_dir);

    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, view == 0 ? GL_FALSE : GL_TRUE);
    if (view >= 2) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    } else {
        glDisable(GL_CULL_FACE);
    }
    floor_quads();
    if (view == 3)
        glCullFace(GL_FRONT);
    draw_tube();
    glDisable(GL_CULL_FACE);

    label(names[view], w, h);
}

static void display(void)
{
    int w = win_w > 1 ? win_w / 2 : 1, h = win_h / 2;
    glViewport(0, 0, win_w, win_h);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_view(0, 0, h, w, h);
    draw_view(1, w, h, w, h);
    draw_view(2, 0, 0, w, h);
    draw_view(3, w, 0, w, h);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 1 ? h : 2;
}

static void idle(void)
{
    orbit += 0.5f;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == ' ') {
        orbiting = !orbiting;
        glutIdleFunc(orbiting ? idle : NULL);
    }
    if (key == 'q' || key == 27) {
        gluDeleteQuadric(tube);
        exit(0);
    }
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT)
        spot_x -= 0.2f;
    if (key == GLUT_KEY_RIGHT)
        spot_x += 0.2f;
    if (key == GLUT_KEY_UP)
        spot_z -= 0.2f;
    if (key == GLUT_KEY_DOWN)
        spot_z += 0.2f;
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat spot[4] = {0.9f, 0.9f, 0.8f, 1.0f};
    static const GLfloat fill[4] = {0.45f, 0.45f, 0.5f, 1.0f};
    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const GLfloat ambient[4] = {0.1f, 0.1f, 0.1f, 1.0f};

    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);

    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, spot);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 28.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 6.0f);

    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glLightfv(GL_LIGHT1, GL_SPECULAR, black);

    tube = gluNewQuadric();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Two-sided lighting and culling");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
