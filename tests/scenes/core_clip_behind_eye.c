/* Geometry behind the eye under glFrustum: triangles with one or two vertices
 * at positive eye z (clip w < 0) must be clipped at the near plane, not
 * projected through the eye. One triangle has two vertices behind the eye,
 * one has a single vertex behind and to the side, and a third lies entirely
 * behind the eye and must vanish. Lines with one end behind the eye are
 * clipped the same way. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(75, 59, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.4, 0.4, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.0f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1.0f, -1.0f, -4.0f);
    glColor3f(0, 1, 0); glVertex3f(-0.5f, -1.0f, 2.0f);
    glColor3f(0, 0, 1); glVertex3f(0.2f, -1.0f, 3.0f);

    glColor3f(1, 1, 0); glVertex3f(0.4f, 0.2f, -3.0f);
    glColor3f(0, 1, 1); glVertex3f(1.5f, 1.0f, -5.0f);
    glColor3f(1, 0, 1); glVertex3f(-2.0f, 0.5f, 1.5f);

    glColor3f(1, 1, 1); glVertex3f(-1.0f, -1.0f, 1.0f);
    glColor3f(1, 1, 1); glVertex3f(1.0f, -1.0f, 2.0f);
    glColor3f(1, 1, 1); glVertex3f(0.0f, 1.0f, 1.5f);
    glEnd();

    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0); glVertex3f(0.6f, -0.6f, -2.0f);
    glColor3f(0, 0.5f, 1); glVertex3f(-0.3f, 0.8f, 4.0f);
    glColor3f(1, 1, 1); glVertex3f(-0.8f, 0.6f, -3.0f);
    glColor3f(1, 0, 0); glVertex3f(0.5f, 0.1f, 0.5f);
    glEnd();
    return scene_end(argc, argv);
}
