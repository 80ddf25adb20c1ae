/* glu_camera.c: the GLU camera helpers, and going between world and window coordinates.
 * gluPerspective (in reshape) and gluLookAt set up a view of a small lit scene on a
 * grid floor. Then:
 *   - gluProject maps the eight corners of the cube to the window, and a 2D overlay
 *     (gluOrtho2D, drawn after switching projection) outlines their bounding box; it also
 *     maps the top of the sphere, where the overlay puts a square marker, a leader line
 *     and a label;
 *   - gluUnProject turns the "mouse" position into a ray (window depth 0 and 1), and a
 *     small ball is put where the ray meets the floor, with a crosshair in the overlay;
 *   - gluUnProject also pins a little XYZ axes gizmo near the lower-left corner of the
 *     window, at the window depth of the world origin.
 * Dragging with the left button moves the pick point, the arrow keys orbit the camera,
 * space toggles the idle orbit and 'q' quits. The first frame uses the initial pick
 * point set in reshape, so it does not depend on where the pointer is. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

static int win_w = 400, win_h = 300;
static double orbit = 35.0;  /* camera angle around the y axis, degrees */
static double height = 5.0;
static int mouse_x, mouse_y; /* GLUT window coordinates: y grows downwards */
static int orbiting = 1;

static const GLdouble cube_centre[3] = {-1.8, 0.6, 0.3};
static const GLdouble sphere_centre[3] = {1.4, 0.8, -1.0};

static void set_colour(float r, float g, float b)
{
    GLfloat c[4];
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

static void floor_grid(void)
{
    int i;
    glDisable(GL_LIGHTING);
    glColor3f(0.45f, 0.45f, 0.5f);
    glBegin(GL_LINES);
    /* Just below y = 0, so the objects standing on the floor never tie in depth. */
    for (i = -5; i <= 5; i++) {
        glVertex3f((float)i, -0.02f, -5.0f);
        glVertex3f((float)i, -0.02f, 5.0f);
        glVertex3f(-5.0f, -0.02f, (float)i);
        glVertex3f(5.0f, -0.02f, (float)i);
    }
    glEnd();
    glEnable(GL_LIGHTING);
}

/* Window coordinates of an object-space point, rounded to whole pixels. */
static void project(const GLdouble *p, const GLdouble *model, const GLdouble *proj,
                    const GLint *view, int *x, int *y, double *z)
{
    GLdouble wx, wy, wz;
    gluProject(p[0], p[1], p[2], model, proj, view, &wx, &wy, &wz);
    *x = (int)floor(wx + 0.5);
    *y = (int)floor(wy + 0.5);
    if (z)
        *z = wz;
}

static void display(void)
{
    static const GLfloat light_pos[4] = {-2.0f, 6.0f, 3.0f, 1.0f};
    GLdouble model[16], proj[16];
    GLint view[4];
    GLdouble near_pt[3], far_pt[3], hit[3], gizmo[3], origin[3] = {0.0, 0.0, 0.0};
    double ex = 9.0 * sin(orbit * PI / 180.0), ez = 9.0 * cos(orbit * PI / 180.0);
    double origin_z, t;
    int box[4], i, sx, sy, pick_x, pick_y;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(ex, height, ez, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    floor_grid();

    glPushMatrix();
    glTranslated(cube_centre[0], cube_centre[1], cube_centre[2]);
    set_colour(0.3f, 0.6f, 0.9f);
    glutSolidCube(1.2);
    glPopMatrix();

    glPushMatrix();
    glTranslated(sphere_centre[0], sphere_centre[1], sphere_centre[2]);
    set_colour(0.9f, 0.5f, 0.2f);
    glutSolidSphere(0.8, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.3f, 0.0f, 2.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    set_colour(0.4f, 0.8f, 0.4f);
    glutSolidCone(0.6, 1.5, 16, 4);
    glPopMatrix();

    /* The matrices as they are now: camera only, the same for every object above. */
    glGetDoublev(GL_MODELVIEW_MATRIX, model);
    glGetDoublev(GL_PROJECTION_MATRIX, proj);
    glGetIntegerv(GL_VIEWPORT, view);

    /* Pick ray through the mouse position, intersected with the floor y = 0. */
    pick_x = mouse_x;
    pick_y = win_h - mouse_y;
    gluUnProject(pick_x, pick_y, 0.0, model, proj, view, &near_pt[0], &near_pt[1], &near_pt[2]);
    gluUnProject(pick_x, pick_y, 1.0, model, proj, view, &far_pt[0], &far_pt[1], &far_pt[2]);
    if (near_pt[1] != far_pt[1]) {
        t = near_pt[1] / (near_pt[1] - far_pt[1]);
        for (i = 0; i < 3; i++)
            hit[i] = near_pt[i] + t * (far_pt[i] - near_pt[i]);
        glPushMatrix();
        glTranslated(hit[0], hit[1], hit[2]);
        set_colour(0.9f, 0.15f, 0.15f);
        glutSolidSphere(0.2, 12, 8);
        glPopMatrix();
    }

    /* Axes gizmo 40 pixels in from the lower-left corner, as deep as the origin. */
    project(origin, model, proj, view, &sx, &sy, &origin_z);
    gluUnProject(40.0, 40.0, origin_z, model, proj, view, &gizmo[0], &gizmo[1], &gizmo[2]);
    glDisable(GL_LIGHTING);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3dv(gizmo);
    glVertex3d(gizmo[0] + 0.6, gizmo[1], gizmo[2]);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex3dv(gizmo);
    glVertex3d(gizmo[0], gizmo[1] + 0.6, gizmo[2]);
    glColor3f(0.3f, 0.5f, 1.0f);
    glVertex3dv(gizmo);
    glVertex3d(gizmo[0], gizmo[1], gizmo[2] + 0.6);
    glEnd();
    glLineWidth(1.0f);

    /* Screen-space bounding box of the cube's corners. */
    box[0] = box[1] = 1 << 30;
    box[2] = box[3] = -(1 << 30);
    for (i = 0; i < 8; i++) {
        GLdouble corner[3];
        corner[0] = cube_centre[0] + ((i & 1) ? 0.6 : -0.6);
        corner[1] = cube_centre[1] + ((i & 2) ? 0.6 : -0.6);
        corner[2] = cube_centre[2] + ((i & 4) ? 0.6 : -0.6);
        project(corner, model, proj, view, &sx, &sy, NULL);
        if (sx < box[0])
            box[0] = sx;
        if (sy < box[1])
            box[1] = sy;
        if (sx > box[2])
            box[2] = sx;
        if (sy > box[3])
            box[3] = sy;
    }

    /* 2D overlay in window coordinates. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);

    glColor3f(1.0f, 1.0f, 0.3f);
    glBegin(GL_LINE_LOOP);
    glVertex2i(box[0] - 3, box[1] - 3);
    glVertex2i(box[2] + 3, box[1] - 3);
    glVertex2i(box[2] + 3, box[3] + 3);
    glVertex2i(box[0] - 3, box[3] + 3);
    glEnd();

    {
        GLdouble top[3];
        top[0] = sphere_centre[0];
        top[1] = sphere_centre[1] + 0.8;
        top[2] = sphere_centre[2];
        project(top, model, proj, view, &sx, &sy, NULL);
    }
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex2i(sx - 3, sy - 3);
    glVertex2i(sx + 3, sy - 3);
    glVertex2i(sx + 3, sy + 3);
    glVertex2i(sx - 3, sy + 3);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2i(sx, sy);
    glVertex2i(sx + 25, sy + 25);
    glVertex2i(sx + 70, sy + 25);
    glEnd();
    glColor3f(0.2f, 0.2f, 0.3f);
    glBegin(GL_QUADS);
    glVertex2i(sx + 30, sy + 28);
    glVertex2i(sx + 70, sy + 28);
    glVertex2i(sx + 70, sy + 40);
    glVertex2i(sx + 30, sy + 40);
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(sx + 33, sy + 30);
    glutBitmapString(GLUT_BITMAP_HELVETICA_10, (const unsigned char *)"sphere");

    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_LINES);
    glVertex2i(pick_x - 8, pick_y);
    glVertex2i(pick_x - 2, pick_y);
    glVertex2i(pick_x + 2, pick_y);
    glVertex2i(pick_x + 8, pick_y);
    glVertex2i(pick_x, pick_y - 8);
    glVertex2i(pick_x, pick_y - 2);
    glVertex2i(pick_x, pick_y + 2);
    glVertex2i(pick_x, pick_y + 8);
    glEnd();

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 0 ? h : 1;
    mouse_x = win_w * 3 / 4;
    mouse_y = win_h * 3 / 4;
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)win_w / win_h, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        mouse_x = x;
        mouse_y = y;
        glutPostRedisplay();
    }
}

static void motion(int x, int y)
{
    mouse_x = x;
    mouse_y = y;
    glutPostRedisplay();
}

static void idle(void)
{
    orbit += 0.5;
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
    if (key == 'q' || key == 27)
        exit(0);
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == GLUT_KEY_LEFT)
        orbit -= 5.0;
    if (key == GLUT_KEY_RIGHT)
        orbit += 5.0;
    if (key == GLUT_KEY_UP && height < 12.0)
        height += 0.5;
    if (key == GLUT_KEY_DOWN && height > 0.5)
        height -= 0.5;
    glutPostRedisplay();
}

static void init(void)
{
    static const GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("GLU camera, project and unproject");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
