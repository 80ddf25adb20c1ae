/* Point clipping at the window edges (pixel-exact ortho). A point is kept or
 * dropped by its centre: wide points whose centre is just inside an edge are
 * drawn and cut by the window, wide points whose centre is just outside
 * vanish entirely, though part of their square would reach into the window.
 * Points beyond the near or far plane vanish too. Sizes 1, 4 and 7. */
#include "scene.h"

static void pt(GLfloat x, GLfloat y, GLfloat z)
{
    glBegin(GL_POINTS);
    glVertex3f(x, y, z);
    glEnd();
}

int main(int argc, char **argv)
{
    int i;
    static const GLfloat sizes[3] = {1.0f, 4.0f, 7.0f};
    scene_begin(45, 37, OSMESA_RGBA);
    scene_pixel_ortho();
    glClear(GL_COLOR_BUFFER_BIT);
    for (i = 0; i < 3; i++) {
        GLfloat s = (GLfloat)(i * 11);
        glPointSize(sizes[i]);
        glColor3f(1, 0, 0);   pt(0.3f, 5.5f + s, 0.0f);    /* inside left */
        glColor3f(1, 1, 0);   pt(-0.3f, 9.5f + s, 0.0f);   /* outside left */
        glColor3f(0, 1, 0);   pt(44.7f, 5.5f + s, 0.0f);   /* inside right */
        glColor3f(0, 1, 1);   pt(45.4f, 9.5f + s, 0.0f);   /* outside right */
        glColor3f(0, 0, 1);   pt(8.5f + s, 0.2f, 0.0f);    /* inside bottom */
        glColor3f(1, 0, 1);   pt(13.5f + s, -0.2f, 0.0f);  /* outside bottom */
        glColor3f(1, 1, 1);   pt(8.5f + s, 36.6f, 0.0f);   /* inside top */
        glColor3f(1, 0.5f, 0); pt(13.5f + s, 37.3f, 0.0f); /* outside top */
        glColor3f(0.5f, 0.5f, 1); pt(20.5f, 8.5f + s, 0.99f);  /* inside near */
        glColor3f(1, 1, 1);   pt(25.5f, 8.5f + s, 1.01f);  /* beyond near */
        glColor3f(0.5f, 1, 0.5f); pt(30.5f, 8.5f + s, -0.99f); /* inside far */
        glColor3f(1, 1, 1);   pt(35.5f, 8.5f + s, -1.01f); /* beyond far */
    }
    glPointSize(5.0f);
    glColor3f(1, 0.5f, 0.5f);
    pt(0.0f, 0.0f, 0.0f);    /* centre on the corner */
    pt(45.0f, 37.0f, 0.0f);
    return scene_end(argc, argv);
}
