/* scene.h: the frame every comparison scene is written in.
 *
 * A scene is one C program that draws with GL 1.x through the OSMesa API and
 * nothing else. The test harness (tests/mesa.rs) builds it twice from the same
 * source, once against litgl (-I include -llitgl) and once against Mesa's
 * libOSMesa (system headers, -lOSMesa), runs both, and compares the images.
 *
 * Usage in a scene:
 *     int main(int argc, char **argv) {
 *         scene_begin(64, 48, OSMESA_RGBA);   // context + buffer, made current
 *         ... GL calls ...
 *         return scene_end(argc, argv);       // glFinish, write argv[1], destroy
 *     }
 *
 * The image is written as a PAM file (P7, RGB_ALPHA, 8 bits) in the client
 * buffer's memory order: row 0 of the file is row 0 of the buffer (the bottom
 * row unless the scene calls OSMesaPixelStore(OSMESA_Y_UP, 0)). Pixels of the
 * BGRA, ARGB and RGB formats are converted to RGBA for the file, so the file
 * shows what the buffer holds in every format.
 */
#ifndef LITGL_SCENE_H
#define LITGL_SCENE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext scene_ctx;
static unsigned char *scene_buf;
static int scene_w, scene_h;
static GLenum scene_format;

static inline int scene_bytes_per_pixel(GLenum format)
{
    return format == OSMESA_RGB ? 3 : 4;
}

/* Creates a context of the given format with a 24-bit depth buffer and makes
 * it current on a zero-filled buffer of w x h pixels. Exits with status 2 on
 * failure. */
static inline void scene_begin_buffers(int w, int h, GLenum format, GLint depth_bits,
                                       GLint stencil_bits)
{
    scene_w = w;
    scene_h = h;
    scene_format = format;
    scene_ctx = OSMesaCreateContextExt(format, depth_bits, stencil_bits, 0, NULL);
    if (!scene_ctx) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        exit(2);
    }
    scene_buf = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!scene_buf || !OSMesaMakeCurrent(scene_ctx, scene_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        exit(2);
    }
}

/* As scene_begin_buffers, without a stencil buffer. */
static inline void scene_begin_ext(int w, int h, GLenum format, GLint depth_bits)
{
    scene_begin_buffers(w, h, format, depth_bits, 0);
}

static inline void scene_begin(int w, int h, GLenum format)
{
    scene_begin_ext(w, h, format, 24);
}

/* A pixel-exact orthographic projection: one unit is one pixel, the origin is
 * the lower-left corner of the viewport, z in [-1, 1]. */
static inline void scene_pixel_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)scene_w, 0.0, (double)scene_h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Writes the buffer to argv[1] (or "scene.pam") and destroys the context.
 * Returns the exit status for main. */
static inline int scene_end(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "scene.pam";
    int bpp = scene_bytes_per_pixel(scene_format);
    FILE *f;
    int i;
    GLenum err;

    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR)
        fprintf(stderr, "note: glGetError() = 0x%x at scene end\n", err);
    f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        return 2;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            scene_w, scene_h);
    for (i = 0; i < scene_w * scene_h; i++) {
        const unsigned char *p = scene_buf + (size_t)i * (size_t)bpp;
        unsigned char rgba[4];
        switch (scene_format) {
        case OSMESA_BGRA: rgba[0] = p[2]; rgba[1] = p[1]; rgba[2] = p[0]; rgba[3] = p[3]; break;
        case OSMESA_ARGB: rgba[0] = p[1]; rgba[1] = p[2]; rgba[2] = p[3]; rgba[3] = p[0]; break;
        case OSMESA_RGB:  rgba[0] = p[0]; rgba[1] = p[1]; rgba[2] = p[2]; rgba[3] = 255; break;
        default:          memcpy(rgba, p, 4); break;
        }
        fwrite(rgba, 1, 4, f);
    }
    fclose(f);
    OSMesaDestroyContext(scene_ctx);
    free(scene_buf);
    return 0;
}

#endif
