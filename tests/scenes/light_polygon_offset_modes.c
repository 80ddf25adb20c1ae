/* glPolygonOffset with the GL_LINE and GL_POINT polygon modes. Each panel
 * draws a tilted, sloped 6x6-quad grid filled (dark, unlit), then the same
 * grid again in GL_LINE or GL_POINT mode (bright) at exactly the same
 * depths before any offset, depth test GL_LESS. Top left: lines with
 * GL_POLYGON_OFFSET_LINE and offset (-1, -2), pulled forward, so the whole
 * grid shows. Top right: points (size 3) with GL_POLYGON_OFFSET_POINT and
 * offset (-1, -2). Bottom left: lines with GL_POLYGON_OFFSET_LINE and
 * offset (2, 8), pushed back behind the fill, so only line pixels outside
 * the filled area survive. Bottom right: the fill with
 * GL_POLYGON_OFFSET_FILL and offset (2, 8), the lines with no offset, so
 * the lines show again. The offset follows each polygon's depth slope (the
 * factor term) plus units of depth resolution. */
#include "scene.h"

static void grid(void)
{
    int i, j;
    for (j = 0; j < 6; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 6; i++) {
            GLfloat x = -1.0f + (GLfloat)i / 3.0f;
            glVertex3f(x, -1.0f + (GLfloat)(j + 1) / 3.0f, 0.0f);
            glVertex3f(x, -1.0f + (GLfloat)j / 3.0f, 0.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    int p;
    scene_begin(128, 96, OSMESA_RGBA);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glPointSize(3.0f);
    for (p = 0; p < 4; p++) {
        glViewport(64 * (p & 1), 48 - 48 * (p / 2), 64, 48);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glColor3f(0.2f, 0.25f, 0.4f);
        if (p == 3) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(2.0f, 8.0f);
        }
        grid();
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, p == 1 ? GL_POINT : GL_LINE);
        glColor3f(1.0f, 0.92f, 0.32f);
        if (p == 0 || p == 2) {
            glEnable(GL_POLYGON_OFFSET_LINE);
            glPolygonOffset(p ? 2.0f : -1.0f, p ? 8.0f : -2.0f);
        } else if (p == 1) {
            glEnable(GL_POLYGON_OFFSET_POINT);
            glPolygonOffset(-1.0f, -2.0f);
        }
        grid();
        glDisable(GL_POLYGON_OFFSET_LINE);
        glDisable(GL_POLYGON_OFFSET_POINT);
    }
    return scene_end(argc, argv);
}
