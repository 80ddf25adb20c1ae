/* glut_text.c: text in GLUT. Under gluOrtho2D(0, w, 0, h), so one unit is one pixel:
 *   - the seven bitmap fonts, one line each, with glutBitmapString at glRasterPos2i
 *     positions, spaced by glutBitmapHeight, each in its own glColor3f (the colour is
 *     latched by glRasterPos, so it is set first);
 *   - a title centred with glutBitmapLength, and a word centred with glutBitmapWidth
 *     whose letters are placed one by one with glutBitmapCharacter, each in a colour;
 *   - a string containing '\n' (glutBitmapString starts each line under the first);
 *   - the classic mistake: a colour set after glRasterPos does not change the text;
 *   - the stroke fonts: GLUT_STROKE_ROMAN with glutStrokeString, centred with
 *     glutStrokeLength, and GLUT_STROKE_MONO_ROMAN character by character with
 *     glutStrokeCharacter, centred with glutStrokeWidth, both scaled with glScalef, in
 *     1- and 2-pixel lines, and one more line of stroke text turned with glRotatef.
 * Keys: 'w' toggles the stroke line width, 'q' quits. */
#include <GL/freeglut.h>
#include <stdlib.h>
#include <string.h>

static int win_w = 480, win_h = 360;
static float stroke_width = 2.0f;

static void *const fonts[7] = {
    GLUT_BITMAP_9_BY_15,     GLUT_BITMAP_8_BY_13,     GLUT_BITMAP_TIMES_ROMAN_10,
    GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
    GLUT_BITMAP_HELVETICA_18,
};
static const char *const font_names[7] = {
    "9_BY_15", "8_BY_13", "TIMES_ROMAN_10", "TIMES_ROMAN_24",
    "HELVETICA_10", "HELVETICA_12", "HELVETICA_18",
};
static const GLfloat font_colours[7][3] = {
    {1.0f, 1.0f, 1.0f}, {1.0f, 0.8f, 0.3f}, {0.6f, 1.0f, 0.6f}, {0.5f, 0.8f, 1.0f},
    {1.0f, 0.6f, 0.6f}, {0.9f, 0.6f, 1.0f}, {0.4f, 1.0f, 1.0f},
};

static const unsigned char *text(const char *s)
{
    return (const unsigned char *)s;
}

/* A string in one bitmap font at (x, y), in the given colour. */
static void bitmap_text(void *font, int x, int y, float r, float g, float b, const char *s)
{
    glColor3f(r, g, b);
    glRasterPos2i(x, y);
    glutBitmapString(font, text(s));
}

static void rainbow_word(const char *word, int y)
{
    static const GLfloat rainbow[7][3] = {
        {1.0f, 0.2f, 0.2f}, {1.0f, 0.6f, 0.1f}, {1.0f, 1.0f, 0.2f}, {0.2f, 1.0f, 0.2f},
        {0.2f, 0.8f, 1.0f}, {0.4f, 0.4f, 1.0f}, {0.8f, 0.3f, 1.0f},
    };
    void *font = GLUT_BITMAP_HELVETICA_18;
    int width = 0, x, i;
    for (i = 0; word[i]; i++)
        width += glutBitmapWidth(font, word[i]);
    x = (win_w - width) / 2;
    for (i = 0; word[i]; i++) {
        glColor3fv(rainbow[i % 7]);
        glRasterPos2i(x, y);
        glutBitmapCharacter(font, word[i]);
        x += glutBitmapWidth(font, word[i]);
    }
}

static void display(void)
{
    const char *title = "GLUT bitmap and stroke fonts";
    const char *roman = "Stroke Roman";
    const char *mono = "MONO 0123";
    char line[64];
    int i, y, width;

    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();

    width = glutBitmapLength(GLUT_BITMAP_TIMES_ROMAN_24, text(title));
    bitmap_text(GLUT_BITMAP_TIMES_ROMAN_24, (win_w - width) / 2, win_h - 28, 1.0f, 1.0f, 0.4f,
                title);

    y = win_h - 36;
    for (i = 0; i < 7; i++) {
        y -= glutBitmapHeight(fonts[i]);
        strcpy(line, font_names[i]);
        strcat(line, ": The quick brown fox");
        bitmap_text(fonts[i], 10, y, font_colours[i][0], font_colours[i][1],
                    font_colours[i][2], line);
    }

    rainbow_word("RAINBOW", y - 30);

    bitmap_text(GLUT_BITMAP_8_BY_13, 350, 70, 0.8f, 0.8f, 0.8f,
                "first line\nsecond line\nthird line");

    glColor3f(1.0f, 0.4f, 0.4f);
    glRasterPos2i(10, 12);
    glColor3f(0.3f, 0.3f, 1.0f); /* too late: the raster colour is already red */
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, text("red, not blue"));

    /* Stroke fonts are drawn with lines in model space: about 119 units above the
     * baseline for capitals, so scale them down to pixels. */
    glColor3f(0.3f, 1.0f, 0.6f);
    glLineWidth(1.0f);
    glPushMatrix();
    width = glutStrokeLength(GLUT_STROKE_ROMAN, text(roman));
    glTranslatef((win_w - width * 0.25f) / 2, y - 75.0f, 0.0f);
    glScalef(0.25f, 0.25f, 0.25f);
    glutStrokeString(GLUT_STROKE_ROMAN, text(roman));
    glPopMatrix();

    glColor3f(1.0f, 0.7f, 0.3f);
    glLineWidth(stroke_width);
    glPushMatrix();
    width = 0;
    for (i = 0; mono[i]; i++)
        width += glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, mono[i]);
    glTranslatef((win_w - width * 0.2f) / 2, y - 115.0f, 0.0f);
    glScalef(0.2f, 0.2f, 0.2f);
    for (i = 0; mono[i]; i++)
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, mono[i]);
    glPopMatrix();

    glColor3f(0.7f, 0.7f, 1.0f);
    glLineWidth(1.0f);
    glPushMatrix();
    glTranslatef(130.0f, 18.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.12f, 0.12f, 0.12f);
    glutStrokeString(GLUT_STROKE_ROMAN, text("tilted 20 degrees"));
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 0 ? h : 1;
    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, win_w, 0.0, win_h);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 'w') {
        stroke_width = stroke_width > 1.0f ? 1.0f : 2.0f;
        glutPostRedisplay();
    }
    if (key == 'q' || key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(480, 360);
    glutCreateWindow("GLUT text");
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
