/* triangle.c: the first program of every graphics course. One triangle with a red, a
 * green and a blue corner, smooth (Gouraud) shaded between them. */
#include "example.h"

int main(int argc, char **argv)
{
    example_begin(256, 256);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(-0.8f, -0.7f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(0.8f, -0.7f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    return example_end(argc, argv, "triangle");
}
