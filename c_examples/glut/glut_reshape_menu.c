/* glut_reshape_menu.c: the parts of a GLUT program around the drawing: a pop-up menu
 * (glutCreateMenu, glutAddMenuEntry, glutAddSubMenu, glutAttachMenu on the right
 * button), keyboard, special-key, mouse, motion, timer and idle callbacks, and a
 * picture that follows the window size. The reshape callback keeps gluPerspective
 * aspect-correct for any window shape; the display callback asks glutGet for the
 * window width and height and fits as many shapes in a row as the width allows
 * (one per 80 pixels), then draws a frame 8 pixels inside the window edges and the
 * window size as text in a 2D overlay.
 * Menu and keys: shape ('1' cube, '2' sphere, '3' torus, '4' teapot), colour, 'w'
 * wireframe via glPolygonMode, arrow keys or left-button drag to turn, 'q' quits. The
 * timer turns the shapes, the idle callback makes them pulse. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { SHAPE_CUBE = 1, SHAPE_SPHERE, SHAPE_TORUS, SHAPE_TEAPOT };
enum { MENU_WIREFRAME = 10, MENU_QUIT };

static const GLfloat palette[4][4] = {
    {0.9f, 0.25f, 0.2f, 1.0f},
    {0.3f, 0.8f, 0.35f, 1.0f},
    {0.3f, 0.5f, 1.0f, 1.0f},
    {0.95f, 0.75f, 0.25f, 1.0f},
};

static int shape = SHAPE_TORUS;
static int colour = 3;
static int wireframe = 0;
static float yaw = 30.0f, pitch = 20.0f;
static float pulse = 0.0f;
static int drag_x, drag_y, dragging = 0;

static void draw_shape(void)
{
    switch (shape) {
    case SHAPE_CUBE:
        glutSolidCube(1.0);
        break;
    case SHAPE_SPHERE:
        glutSolidSphere(0.6, 20, 14);
        break;
    case SHAPE_TORUS:
        glutSolidTorus(0.18, 0.45, 12, 24);
        break;
    default:
        glutSolidTeapot(0.45);
        break;
    }
}

static void overlay(int w, int h)
{
    char size_text[32];
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);

    glColor3f(0.8f, 0.8f, 0.9f);
    glBegin(GL_LINE_LOOP);
    glVertex2i(8, 8);
    glVertex2i(w - 8, 8);
    glVertex2i(w - 8, h - 8);
    glVertex2i(8, h - 8);
    glEnd();

    sprintf(size_text, "%d x %d", w, h);
    glColor3f(1.0f, 1.0f, 0.5f);
    glRasterPos2i(16, h - 26);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)size_text);

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

static void display(void)
{
    static const GLfloat light_pos[4] = {-1.0f, 2.0f, 3.0f, 0.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    int count = w / 80 > 0 ? w / 80 : 1, i;
    float aspect = (float)w / (h > 0 ? h : 1);
    /* The row fills 80% of the visible width at the depth of the shapes (z = 0). */
    float half_width = 6.0f * (float)tan(22.5 * 3.14159265358979323846 / 180.0) * aspect;
    float spacing = 1.6f * half_width / count;
    float scale = spacing < 1.4f ? spacing / 1.4f : 1.0f;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, palette[colour]);
    glPolygonMode(GL_FRONT_AND_BACK, wireframe ? GL_LINE : GL_FILL);

    for (i = 0; i < count; i++) {
        glPushMatrix();
        glTranslatef((i - (count - 1) / 2.0f) * spacing, 0.0f, 0.0f);
        glRotatef(pitch, 1.0f, 0.0f, 0.0f);
        glRotatef(yaw + i * 25.0f, 0.0f, 1.0f, 0.0f);
        glScalef(scale * (1.0f + 0.1f * (float)sin(pulse + i)), scale, scale);
        draw_shape();
        glPopMatrix();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    overlay(w, h);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (h > 0 ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void menu(int item)
{
    if (item >= SHAPE_CUBE && item <= SHAPE_TEAPOT)
        shape = item;
    else if (item == MENU_WIREFRAME)
        wireframe = !wireframe;
    else if (item == MENU_QUIT)
        exit(0);
    glutPostRedisplay();
}

static void colour_menu(int item)
{
    colour = item;
    glutPostRedisplay();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key >= '1' && key <= '4')
        shape = SHAPE_CUBE + (key - '1');
    else if (key == 'w')
        wireframe = !wireframe;
    else if (key == 'q' || key == 27)
        exit(0);
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case GLUT_KEY_LEFT:
        yaw -= 5.0f;
        break;
    case GLUT_KEY_RIGHT:
        yaw += 5.0f;
        break;
    case GLUT_KEY_UP:
        pitch -= 5.0f;
        break;
    case GLUT_KEY_DOWN:
        pitch += 5.0f;
        break;
    }
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON) {
        dragging = state == GLUT_DOWN;
        drag_x = x;
        drag_y = y;
    }
}

static void motion(int x, int y)
{
    if (!dragging)
        return;
    yaw += (float)(x - drag_x);
    pitch += (float)(y - drag_y);
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
}

static void timer(int value)
{
    yaw += 2.0f;
    glutPostRedisplay();
    glutTimerFunc(40, timer, value + 1);
}

static void idle(void)
{
    pulse += 0.05f;
    glutPostRedisplay();
}

static void make_menus(void)
{
    int colours = glutCreateMenu(colour_menu);
    int shapes;
    glutAddMenuEntry("Red", 0);
    glutAddMenuEntry("Green", 1);
    glutAddMenuEntry("Blue", 2);
    glutAddMenuEntry("Gold", 3);
    shapes = glutCreateMenu(menu);
    glutAddMenuEntry("Cube", SHAPE_CUBE);
    glutAddMenuEntry("Sphere", SHAPE_SPHERE);
    glutAddMenuEntry("Torus", SHAPE_TORUS);
    glutAddMenuEntry("Teapot", SHAPE_TEAPOT);
    glutCreateMenu(menu);
    glutAddSubMenu("Shape", shapes);
    glutAddSubMenu("Colour", colours);
    glutAddMenuEntry("Wireframe on/off", MENU_WIREFRAME);
    glutAddMenuEntry("Quit", MENU_QUIT);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
}

int main(int argc, char **argv)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 250);
    glutInitWindowPosition(200, 150);
    glutCreateWindow("Reshape, menus and callbacks");

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    make_menus();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutTimerFunc(40, timer, 0);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
