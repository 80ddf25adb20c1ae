/* Framebuffer format: OSMESA_RGB (3 bytes a pixel, no alpha in the buffer;
 * the file shows alpha 255) on an odd width, so rows are 111 bytes and not
 * 4-byte aligned. Only whole-buffer clears are used, and the image is one
 * colour: Mesa 22.3.6 llvmpipe corrupts an OSMESA_RGB buffer on every path
 * that goes through its fragment pipeline (points, lines, triangles, and
 * even scissored or colour-masked clears write 4-byte pixels at wrong
 * offsets), so nothing else can be compared. The three channels differ and
 * the second clear must fully replace the first. */
#include "scene.h"

int main(int argc, char **argv)
{
    scene_begin(37, 29, OSMESA_RGB);
    (void)scene_pixel_ortho;
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(0.1f, 0.4f, 0.7f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT);
    return scene_end(argc, argv);
}
