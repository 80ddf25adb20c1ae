/*
 * A process that forks after drawing with litgl's drawing threads: the child (which has
 * none of those threads) must draw, destroy its context, and draw with a new one; then the
 * parent draws again, then forks in the middle of a batch and both finish it. Exits 0 when every drawing came out white, 1 otherwise; a child that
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

/* A batch of n triangles, large enough to be shaded and rasterized on several threads;
 * with fork_at >= 0, fork() is called before triangle fork_at, and its result stored in
 * *child. True when the centre pixel came out white. */
static int draw_triangles(int n, int fork_at, pid_t *child)
{
    int i;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < n; i++) {
        float x = (float)(i % 100) / 50.0f - 1.0f, y = (float)(i / 100 % 100) / 50.0f - 1.0f;
        if (i == fork_at && (*child = fork()) == 0)
            alarm(30);
        glVertex3f(x, y, 0);
        glVertex3f(x + 0.5f, y, 0);
        glVertex3f(x, y + 0.5f, 0);
    }
    glEnd();
    glFinish();
    return buf[(SIZE / 2 * SIZE + SIZE / 2) * 4] == 255;
}

/* A checksum of the whole image, 1 to 250 (a child's exit status). */
static int checksum(void)
{
    unsigned long h = 0;
    int i;
    for (i = 0; i < SIZE * SIZE * 4; i++)
        h = h * 31 + buf[i];
    return (int)(h % 250) + 1;
}

static int draw(void)
{
    pid_t none;
    return draw_triangles(30000, -1, &none);
}

/* Like draw(), but fork()s in the middle of the batch, while the drawing threads may be
 * shading its first runs (litgl shades a batch's full runs while it is recorded): the
 * child finishes the batch without those threads, the parent with them. Returns 1 in
 * the parent when both drew white and the same image, 0 otherwise; the child exits with
 * its image's checksum (0 if not white). */
static int draw_forking_mid_batch(void)
{
    int status;
    pid_t child = -1;
    int ok = draw_triangles(60000, 20000, &child);
    if (child == 0)
        _exit(ok ? checksum() : 0);
    if (child < 0 || waitpid(child, &status, 0) != child || !WIFEXITED(status) ||
        WEXITSTATUS(status) != checksum())
        return 0;
    return ok;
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
    ok = draw() && draw_forking_mid_batch() && draw();
    OSMesaDestroyContext(c);
    return ok ? 0 : 1;
}
