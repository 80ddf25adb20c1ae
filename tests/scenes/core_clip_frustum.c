/* Clipping under an asymmetric glFrustum (near 1, far 10): triangles in
 * perspective cross each of the six clip planes. The left, right, bottom and
 * top ones stick out of the view; one reaches from in front of the near plane
 * to behind it, one reaches past the far plane, so both are cut along a line
 * with perspective-correct colours at the new vertices. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(89, 61, OSMESA_RGBA);
    (void)scene_pixel_ortho;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.7, -0.5, 0.55, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_COLOR_BUFFER_BIT);

    glBegin(GL_TRIANGLES);
    /* left, at depth 3 */
    glColor3f(1, 0, 0); glVertex3f(-3.5f, 0.2f, -3.0f);
    glColor3f(0, 1, 0); glVertex3f(-1.5f, 1.0f, -3.0f);
    glColor3f(0, 0, 1); glVertex3f(-1.2f, -0.8f, -2.5f);
    /* right, sloping in depth */
    glColor3f(1, 1, 0); glVertex3f(3.0f, -0.3f, -2.0f);
    glColor3f(0, 1, 1); glVertex3f(1.0f, 0.4f, -4.0f);
    glColor3f(1, 0, 1); glVertex3f(1.8f, -1.0f, -3.0f);
    /* bottom */
    glColor3f(1, 0.5f, 0); glVertex3f(-0.6f, -1.2f, -3.0f);
    glColor3f(0, 0.5f, 1); glVertex3f(0.4f, -2.5f, -3.0f);
    glColor3f(1, 1, 1); glVertex3f(0.7f, -0.9f, -3.5f);
    /* top */
    glColor3f(1, 1, 1); glVertex3f(-0.9f, 1.0f, -3.0f);
    glColor3f(1, 0, 0); glVertex3f(0.8f, 1.2f, -3.2f);
    glColor3f(0, 0, 1); glVertex3f(0.1f, 2.4f, -2.8f);
    /* near: two vertices at z = -3, one at z = -0.4 (in front of the near plane) */
    glColor3f(1, 0, 0); glVertex3f(-1.5f, -1.2f, -3.0f);
    glColor3f(0, 1, 0); glVertex3f(-0.1f, 0.05f, -0.4f);
    glColor3f(0, 0, 1); glVertex3f(0.9f, -1.0f, -3.0f);
    /* far: from z = -6 to z = -16 */
    glColor3f(1, 1, 0); glVertex3f(0.5f, -0.6f, -6.0f);
    glColor3f(0, 1, 1); glVertex3f(4.0f, 4.5f, -16.0f);
    glColor3f(1, 0, 1); glVertex3f(-1.0f, 2.5f, -14.0f);
    glEnd();
    return scene_end(argc, argv);
}
