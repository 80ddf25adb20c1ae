/* example.h: the frame of the OSMesa examples. Each example draws into an off-screen
 * context and writes a PNG with litglWritePNG: to the path in LITGL_OUTPUT (set by
 * `litgl render`), else to the path given as the first argument, else to NAME.png. */
#ifndef LITGL_EXAMPLE_H
#define LITGL_EXAMPLE_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

static OSMesaContext example_ctx;
static unsigned char *example_buf;

/* Creates a w x h RGBA context with a depth buffer and makes it current. */
static inline void example_begin(int w, int h)
{
    example_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    example_buf = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!example_ctx || !example_buf ||
        !OSMesaMakeCurrent(example_ctx, example_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "cannot create an OSMesa context\n");
        exit(1);
    }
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
    ok = litglWritePNG(path);
    OSMesaDestroyContext(example_ctx);
    free(example_buf);
    if (!ok) {
        fprintf(stderr, "cannot write %s\n", path);
        return 1;
    }
    return 0;
}

#endif
