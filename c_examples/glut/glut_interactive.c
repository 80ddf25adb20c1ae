/* glut_interactive.c: one program wired to every kind of GLUT input. A lit solid shape
 * (glutSolidSphere, Torus, Cone or Cylinder) turns in front of an orbiting camera, with
 * a HUD line at the bottom showing the state, e.g. "sphere  slices 16  smooth  lit  fill",
 * drawn with glutBitmapString in GLUT_BITMAP_HELVETICA_12 under gluOrtho2D.
 *   - keyboard (glutKeyboardFunc): 'w' toggles wireframe (glPolygonMode GL_LINE),
 *     'l' lighting, 's' flat / smooth shading (glShadeModel), '+' and '-' change the
 *     slice count by 4 (the stacks, sides and rings follow it), space pauses the spin,
 *     'q' quits;
 *   - special keys (glutSpecialFunc): the arrows turn the shape;
 *   - mouse and motion (glutMouseFunc, glutMotionFunc): dragging with the left button
 *     held orbits the camera (gluLookAt from yaw and pitch), a right click cycles the
 *     shape;
 *   - idle (glutIdleFunc): the spin advances by 0.09 degrees per millisecond of
 *     glutGet(GLUT_ELAPSED_TIME), so it runs at 90 degrees a second at any frame rate;
 *   - timer (glutTimerFunc): every 500 ms it toggles the dot at the end of the HUD line
 *     and re-arms itself.
 * The clock is read only in the idle callback, so the first frame does not depend on
 * when it is drawn. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define SHAPES 4

static int win_w = 400, win_h = 300;
static int shape = 0;
static int slices = 16;
static int wireframe = 0;
static int lighting = 1;
static int smooth = 1;
static int animating = 1;
static int beat = 1;
static float anim_angle = 0.0f;
static int last_ms = 0;
static float spin = 0.0f;
static float tilt = 20.0f;
static float cam_yaw = 25.0f;
static float cam_pitch = 20.0f;
static int dragging = 0;
static int drag_x = 0, drag_y = 0;

static const char *const shape_names[SHAPES] = {"sphere", "torus", "cone", "cylinder"};
static const GLfloat shape_colours[SHAPES][4] = {
    {0.9f, 0.35f, 0.25f, 1.0f},
    {0.95f, 0.75f, 0.3f, 1.0f},
    {0.35f, 0.8f, 0.4f, 1.0f},
    {0.35f, 0.55f, 1.0f, 1.0f},
};

static void draw_shape(void)
{
    int stacks = slices / 4 > 1 ? slices / 4 : 1;
    switch (shape) {
    case 0:
        glutSolidSphere(1.2, slices, slices / 2);
        break;
    case 1:
        glutSolidTorus(0.4, 0.9, slices / 2, slices);
        break;
    case 2:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.9f);
        glutSolidCone(1.1, 1.9, slices, stacks);
        break;
    default:
        glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
        glTranslatef(0.0f, 0.0f, -0.9f);
        glutSolidCylinder(0.9, 1.8, slices, stacks);
        break;
    }
}

static void draw_scene(void)
{
    static const GLfloat light_pos[4] = {3.0f, 4.0f, 5.0f, 1.0f};
    static const GLfloat white[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    const GLfloat *colour = shape_colours[shape];
    GLfloat ambient[4];
    double yaw = cam_yaw * 3.14159265358979 / 180.0;
    double pitch = cam_pitch * 3.14159265358979 / 180.0;
    double dist = 6.0;
    int k;

    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)win_w / (win_h > 0 ? win_h : 1), 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(dist * cos(pitch) * sin(yaw), dist * sin(pitch), dist * cos(pitch) * cos(yaw),
              0.0, 0.1, 0.0, 0.0, 1.0, 0.0);
    /* The light is fixed in the world, so orbiting the camera moves the highlight. */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    glEnable(GL_DEPTH_TEST);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, wireframe ? GL_LINE : GL_FILL);
    if (lighting) {
        for (k = 0; k < 3; k++)
            ambient[k] = 0.25f * colour[k];
        ambient[3] = 1.0f;
        glEnable(GL_LIGHTING);
        glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, colour);
        glMaterialfv(GL_FRONT, GL_SPECULAR, white);
        glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    } else {
        glDisable(GL_LIGHTING);
        glColor3fv(colour);
    }

    glPushMatrix();
    glRotatef(tilt, 1.0f, 0.0f, 0.0f);
    glRotatef(spin + anim_angle, 0.0f, 1.0f, 0.0f);
    draw_shape();
    glPopMatrix();

    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
}

/* The HUD: the state line, a key reminder and the timer's blinking dot. */
static void draw_hud(void)
{
    char line[96];
    int width;

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    snprintf(line, sizeof line, "%s  slices %d  %s  %s  %s", shape_names[shape], slices,
             smooth ? "smooth" : "flat", lighting ? "lit" : "unlit",
             wireframe ? "wire" : "fill");
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(8, 10);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)line);
    width = glutBitmapLength(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)line);

    glColor3f(0.6f, 0.65f, 0.75f);
    glRasterPos2i(8, win_h - 16);
    glutBitmapString(GLUT_BITMAP_HELVETICA_10,
                     (const unsigned char *)"w l s + -   arrows   left drag: camera   "
                                            "right click: shape");

    if (beat) {
        glPointSize(6.0f);
        glColor3f(1.0f, 0.3f, 0.3f);
        glBegin(GL_POINTS);
        glVertex2f(8.0f + width + 10.0f, 14.0f);
        glEnd();
        glPointSize(1.0f);
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_scene();
    draw_hud();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

/* The only place the clock is read: the spin follows the elapsed milliseconds. */
static void idle(void)
{
    int now = glutGet(GLUT_ELAPSED_TIME);
    if (animating) {
        anim_angle += (now - last_ms) * 0.09f;
        anim_angle = fmodf(anim_angle, 360.0f);
    }
    last_ms = now;
    glutPostRedisplay();
}

static void timer(int value)
{
    beat = !beat;
    glutPostRedisplay();
    glutTimerFunc(500, timer, value + 1);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'w':
        wireframe = !wireframe;
        break;
    case 'l':
        lighting = !lighting;
        break;
    case 's':
        smooth = !smooth;
        break;
    case '+':
    case '=':
        if (slices < 64)
            slices += 4;
        break;
    case '-':
        if (slices > 4)
            slices -= 4;
        break;
    case ' ':
        animating = !animating;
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
        spin -= 10.0f;
        break;
    case GLUT_KEY_RIGHT:
        spin += 10.0f;
        break;
    case GLUT_KEY_UP:
        tilt -= 10.0f;
        break;
    case GLUT_KEY_DOWN:
        tilt += 10.0f;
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
    } else if (button == GLUT_RIGHT_BUTTON && state == GLUT_DOWN) {
        shape = (shape + 1) % SHAPES;
        glutPostRedisplay();
    }
}

/* Half a degree of orbit per pixel dragged; the pitch stays short of the poles. */
static void motion(int x, int y)
{
    if (!dragging)
        return;
    cam_yaw -= 0.5f * (x - drag_x);
    cam_pitch += 0.5f * (y - drag_y);
    if (cam_pitch > 85.0f)
        cam_pitch = 85.0f;
    if (cam_pitch < -85.0f)
        cam_pitch = -85.0f;
    drag_x = x;
    drag_y = y;
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat dim[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.08f, 0.09f, 0.14f, 1.0f);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, dim);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Interactive GLUT");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutTimerFunc(500, timer, 0);
    glutMainLoop();
    return 0;
}
