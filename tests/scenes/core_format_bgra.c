/* Framebuffer format: OSMESA_BGRA byte order; the file converts it back to RGBA, so it
 * must match core_format_rgba exactly. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(37, 29, OSMESA_BGRA);
    scene_pixel_ortho();
    glClearColor(0.1f, 0.4f, 0.7f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(3, 17, 9, 7);
    glClearColor(0.9f, 0.3f, 0.05f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(30, 1, 6, 27);
    glClearColor(0.2f, 1.0f, 0.55f, 0.35f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.2f, 0.0f, 0.6f); glVertex3f(2.0f, 2.0f, 0.5f);
    glColor4f(0.0f, 0.8f, 0.3f, 1.0f); glVertex3f(30.0f, 5.0f, -0.5f);
    glColor4f(0.9f, 0.9f, 0.1f, 0.2f); glVertex3f(6.0f, 26.0f, 0.0f);
    glColor4f(0.3f, 0.0f, 1.0f, 0.4f); glVertex3f(35.0f, 27.0f, 0.9f);
    glColor4f(0.6f, 1.0f, 0.9f, 0.8f); glVertex3f(12.0f, 12.0f, -0.9f);
    glColor4f(1.0f, 0.5f, 0.7f, 0.0f); glVertex3f(33.0f, 9.0f, -0.1f);
    glEnd();
    glBegin(GL_LINES);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f); glVertex2f(1.5f, 27.5f);
    glColor4f(0.0f, 0.0f, 0.0f, 0.1f); glVertex2f(20.5f, 20.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor4f(0.8f, 0.1f, 0.4f, 0.3f); glVertex2f(33.5f, 2.5f);
    glEnd();
    return scene_end(argc, argv);
}
