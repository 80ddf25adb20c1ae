/* example.h: the frame of the examples. Each example draws into an off-screen OSMesa
 * context and writes what it drew to the path in LITGL_OUTPUT (set by `litgl render`),
 * else to the path given as the first argument, else to NAME.png.
 *
 * A path ending in ".pam" gets a PAM file (P7 RGB_ALPHA, top row first) written here,
 * which works with any OSMesa, Mesa's included: the tests build every example against
 * both and compare. Any other path gets a PNG from litglWritePNG, litgl's extension
 * (with Mesa, which has no PNG writer, a PAM is written there instead). */
#ifndef LITGL_EXAMPLE_H
#define LITGL_EXAMPLE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static OSMesaContext example_ctx;
static unsigned char *example_buf;
static int example_w, example_h;

/* Creates a w x h RGBA context with a 24-bit depth buffer and makes it current. */
static inline void example_begin(int w, int h)
{
    example_w = w;
    example_h = h;
    example_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    example_buf = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!example_ctx || !example_buf ||
        !OSMesaMakeCurrent(example_ctx, example_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(1);
    }
}

/* Writes the client buffer as a PAM, top row first. Returns 1 on success. */
static inline int example_write_pam(const char *path)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f)
        return 0;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            example_w, example_h);
    /* Row 0 of the client buffer is the bottom row. */
    for (y = example_h - 1; y >= 0; y--)
        fwrite(example_buf + (size_t)y * (size_t)example_w * 4, 4, (size_t)example_w, f);
    return fclose(f) == 0;
}

static inline int example_is_pam(const char *path)
{
    size_t n = strlen(path);
    return n >= 4 && strcmp(path + n - 4, ".pam") == 0;
}

/* Writes the image and destroys the context; returns main's exit status. */
static inline int example_end(int argc, char **argv, const char *name)
{
    const char *path = getenv("LITGL_OUTPUT");
    char fallback[256];
    int ok;
    if (!path || !*path) {
        if (argc > 1) {
            path = argv[1];
        } else {
            snprintf(fallback, sizeof fallback, "%s.png", name);
            path = fallback;
        }
    }
    glFinish();
#ifdef LITGL_GL_H
    ok = example_is_pam(path) ? example_write_pam(path) : litglWritePNG(path);
#else
    ok = example_write_pam(path);
#endif
    OSMesaDestroyContext(example_ctx);
    free(example_buf);
    if (!ok) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    return 0;
}

#endif
