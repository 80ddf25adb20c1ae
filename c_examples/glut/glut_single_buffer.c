/* glut_single_buffer.c: a single-buffered 2D program in the style of a first graphics
 * lab: GLUT_SINGLE | GLUT_RGB, gluOrtho2D so that one unit is one pixel, and glFlush at
 * the end of the display callback instead of glutSwapBuffers. It draws
 *   - points of sizes 1 to 8 (glPointSize);
 *   - lines of widths 1 to 6 (glLineWidth): diagonals and horizontals;
 *   - a GL_LINE_STRIP zigzag and a GL_LINE_LOOP star;
 *   - filled polygons: a smooth-shaded triangle, a flat-shaded GL_POLYGON hexagon, a
 *     GL_TRIANGLE_FAN disc, a GL_QUAD_STRIP band, a GL_TRIANGLE_STRIP ribbon, and a
 *     pentagon drawn twice with glPolygonMode GL_LINE and GL_POINT.
 * Clicking the left button adds a point where the mouse is (at most 64), 'c' clears
 * them, 'q' quits. */
#include <GL/glut.h>
#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979323846
#define MAX_CLICKS 64

static int win_w = 320, win_h = 240;
static int clicks[MAX_CLICKS][2];
static int click_count = 0;

static void points_row(void)
{
    int i;
    glColor3f(1.0f, 1.0f, 0.4f);
    for (i = 1; i <= 8; i++) {
        glPointSize((float)i);
        glBegin(GL_POINTS);
        glVertex2i(20 + (i - 1) * 22, 220);
        glEnd();
    }
    glPointSize(1.0f);
}

static void lines(void)
{
    int i;
    for (i = 1; i <= 6; i++) {
        glLineWidth((float)i);
        glColor3f(0.3f + 0.1f * i, 1.0f - 0.1f * i, 0.6f);
        glBegin(GL_LINES);
        glVertex2i(10 + (i - 1) * 22, 140);
        glVertex2i(30 + (i - 1) * 22, 195);
        glVertex2i(160, 200 - i * 10);
        glVertex2i(230, 200 - i * 10);
        glEnd();
    }
    glLineWidth(1.0f);

    glColor3f(0.4f, 0.8f, 1.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 6; i++)
        glVertex2i(190 + i * 10, 225 + (i % 2 ? 10 : -10));
    glEnd();

    glColor3f(1.0f, 0.5f, 0.8f);
    glLineWidth(2.0f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        double a = PI / 2 + i * 4 * PI / 5;
        glVertex2d(280 + 30 * cos(a), 165 + 30 * sin(a));
    }
    glEnd();
    glLineWidth(1.0f);
}

static void polygons(void)
{
    int i;

    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2i(10, 70);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2i(70, 70);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2i(40, 125);
    glEnd();

    /* Flat shading: a GL_POLYGON takes the colour of its first vertex (GL 1.5 §2.14.7). */
    glShadeModel(GL_FLAT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        double a = i * PI / 3;
        glColor3f(0.9f, 0.6f - 0.1f * i, 0.1f * i);
        glVertex2d(110 + 28 * cos(a), 97 + 28 * sin(a));
    }
    glEnd();
    glShadeModel(GL_SMOOTH);

    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2i(175, 97);
    for (i = 0; i <= 24; i++) {
        double a = i * 2 * PI / 24;
        glColor3f(0.5f + 0.5f * (float)cos(a), 0.5f + 0.5f * (float)sin(a), 0.8f);
        glVertex2d(175 + 28 * cos(a), 97 + 28 * sin(a));
    }
    glEnd();

    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 6; i++) {
        glColor3f(0.2f, 0.3f + 0.1f * i, 0.9f - 0.1f * i);
        glVertex2i(220 + i * 15, 70 + (i % 2) * 8);
        glVertex2i(220 + i * 15, 118 + (i % 2) * 8);
    }
    glEnd();

    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 10; i++) {
        glColor3f(i % 2 ? 1.0f : 0.4f, 0.4f, i % 3 ? 0.3f : 1.0f);
        glVertex2i(10 + i * 20, i % 2 ? 50 : 15);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);

    glColor3f(0.9f, 0.9f, 0.9f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; i++) {
        double a = PI / 2 + i * 2 * PI / 5;
        glVertex2d(250 + 22 * cos(a), 32 + 22 * sin(a));
    }
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1.0f, 0.3f, 0.3f);
    glBegin(GL_POLYGON);
    for (i = 0; i < 5; i++) {
        double a = PI / 2 + i * 2 * PI / 5;
        glVertex2d(295 + 18 * cos(a), 32 + 18 * sin(a));
    }
    glEnd();
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    points_row();
    lines();
    polygons();

    glColor3f(1.0f, 1.0f, 1.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < click_count; i++)
        glVertex2i(clicks[i][0], clicks[i][1]);
    glEnd();
    glPointSize(1.0f);

    glFlush();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN && click_count < MAX_CLICKS) {
        clicks[click_count][0] = x;
        clicks[click_count][1] = win_h - y;
        click_count++;
        glutPostRedisplay();
    }
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'c') {
        click_count = 0;
        glutPostRedisplay();
    }
    if (key == 'q' || key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutInitWindowPosition(50, 50);
    glutCreateWindow("Single buffer: points, lines, polygons");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
