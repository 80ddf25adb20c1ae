/* capture.c: preloaded into a GLUT program running with freeglut and Mesa under Xvfb,
 * it writes the program's first frame to the PAM file named by LITGL_CAPTURE and exits,
 * by the same rule litgl's headless GLUT uses: a frame is complete at glutSwapBuffers
 * for double-buffered windows, or when the display callback returns otherwise; idle and
 * timer callbacks never run before it. The image is written top row first, as RGBA with
 * alpha 255 unless the window has an alpha channel.
 *
 * Build: gcc -shared -fPIC capture.c -o capture.so -ldl -lGL -lglut */
#define _GNU_SOURCE
#include <GL/freeglut.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

static void (*user_display)(void);

static void capture(GLenum buffer)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT), y;
    int alpha = glutGet(GLUT_WINDOW_ALPHA_SIZE) > 0;
    const char *path = getenv("LITGL_CAPTURE");
    unsigned char *px = malloc((size_t)w * (size_t)h * 4);
    FILE *f;
    if (!px || !path)
        exit(3);
    glFinish();
    glReadBuffer(buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    f = fopen(path, "wb");
    if (!f)
        exit(3);
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--) {
        unsigned char *row = px + (size_t)y * (size_t)w * 4;
        int x;
        if (!alpha)
            for (x = 0; x < w; x++)
                row[4 * x + 3] = 255;
        fwrite(row, 4, (size_t)w, f);
    }
    fclose(f);
    exit(0);
}

static void display_wrapper(void)
{
    if (user_display)
        user_display();
    if (!(glutGet(GLUT_WINDOW_DOUBLEBUFFER)))
        capture(GL_FRONT);
}

void glutDisplayFunc(void (*callback)(void))
{
    void (*real)(void (*)(void)) = (void (*)(void (*)(void)))dlsym(RTLD_NEXT, "glutDisplayFunc");
    user_display = callback;
    real(display_wrapper);
}

void glutSwapBuffers(void)
{
    capture(GL_BACK);
}

/* The first frame is the state right after initialisation. */
void glutIdleFunc(void (*callback)(void))
{
    (void)callback;
}

void glutTimerFunc(unsigned int msecs, void (*callback)(int), int value)
{
    (void)msecs;
    (void)callback;
    (void)value;
}
