/*
 * A process that forks after drawing with litgl's drawing threads: the child (which has
 * none of those threads) must draw, destroy its context, and draw with a new one; then the
 * parent draws again. Exits 0 when every drawing came out white, 1 otherwise; a child that
 * hangs is ended by alarm() (and so exits with a signal).
 */
#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#define SIZE 256

static unsigned char buf[SIZE * SIZE * 4];

/* A batch large enough to be shaded and rasterized on several threads; true when the
 * centre pixel came out white. */
static int draw(void)
{
    int i;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 30000; i++) {
        float x = (float)(i % 100) / 50.0f - 1.0f, y = (float)(i / 100 % 100) / 50.0f - 1.0f;
        glVertex3f(x, y, 0);
        glVertex3f(x + 0.5f, y, 0);
        glVertex3f(x, y + 0.5f, 0);
    }
    glEnd();
    glFinish();
    return buf[(SIZE / 2 * SIZE + SIZE / 2) * 4] == 255;
}

static OSMesaContext start(void)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, SIZE, SIZE))
        exit(1);
    return c;
}

int main(void)
{
    int status, ok;
    pid_t child;
    OSMesaContext c = start();
    if (!draw())
        return 1;
    child = fork();
    if (child < 0)
        return 1;
    if (child == 0) {
        alarm(30);
        ok = draw();
        OSMesaDestroyContext(c);
        c = start();
        ok = ok && draw();
        OSMesaDestroyContext(c);
        _exit(ok ? 0 : 1);
    }
    if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return 1;
    ok = draw();
    OSMesaDestroyContext(c);
    return ok ? 0 : 1;
}
