/* glClearColor with fractional values, including ones that land exactly or
 * almost exactly half-way between two 8-bit levels (0.1, 0.3, 0.5, 0.7 times
 * 255), negative and above-one values (clamped), and tiny values. Each value
 * is cleared into its own scissored cell; the bottom row then draws the same
 * colours as flat quads, so clear and draw conversions can be compared. */
#include "scene.h"

int main(int argc, char **argv)
{
    static const GLfloat v[12][4] = {
        {0.1f, 0.3f, 0.5f, 0.7f},     {0.2f, 0.4f, 0.6f, 0.8f},
        {0.002f, 0.998f, 0.0019f, 0.0021f}, {1.0f / 255.0f, 2.0f / 255.0f, 0.5f / 255.0f, 1.5f / 255.0f},
        {-0.5f, 1.5f, 0.25f, 0.75f},  {0.123f, 0.456f, 0.789f, 0.999f},
        {0.9f, 0.7f, 0.3f, 0.1f},     {0.51f, 0.49f, 0.501f, 0.499f},
        {0.05f, 0.15f, 0.35f, 0.45f}, {0.55f, 0.65f, 0.85f, 0.95f},
        {0.333333f, 0.666667f, 0.0f, 1.0f}, {0.01f, 0.99f, 0.5f, 0.25f}
    };
    int i;
    scene_begin(61, 31, OSMESA_RGBA);
    scene_pixel_ortho();
    glClearColor(0.6f, 0.1f, 0.4f, 0.3f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (i = 0; i < 12; i++) {
        glScissor(1 + 10 * (i % 6), 11 + 10 * (i / 6), 9, 9);
        glClearColor(v[i][0], v[i][1], v[i][2], v[i][3]);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
    glShadeModel(GL_FLAT);
    for (i = 0; i < 6; i++) {
        GLfloat x = 1.0f + 10.0f * (GLfloat)i;
        glColor4fv(v[i == 5 ? 6 : i]);
        glBegin(GL_QUADS);
        glVertex2f(x, 1.0f); glVertex2f(x + 9.0f, 1.0f);
        glVertex2f(x + 9.0f, 10.0f); glVertex2f(x, 10.0f);
        glEnd();
    }
    return scene_end(argc, argv);
}
