/*
 * This machine's floor for the API scenes of bench.c: ns per call of a function in a
 * shared library that only stores its vertex (floor_vertex3f in call_floor_lib.c), called
 * in bench.c's api_scene loop. The 3.5 ns target for glVertex3f was set where
 * this floor measured about 2.2 ns; benches/mesa_ratio.rs measures it in the same run as
 * the API scenes, since this VM's speed changes from hour to hour.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define CALLS 1000002

struct vertex {
    float x, y, z, w;
};

void floor_begin(struct vertex *buffer, size_t n);
void floor_vertex3f(float x, float y, float z);

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int main(void)
{
    struct vertex *buffer = malloc(CALLS * sizeof *buffer);
    double t[10];
    int frames = 10, f, i;
    if (!buffer)
        return 2;
    for (f = 0; f < frames; f++) {
        double t0 = now_ms();
        floor_begin(buffer, CALLS);
        for (i = 0; i < CALLS; i++) {
            float k = (float)(i % 3);
            floor_vertex3f(5.0f + k, 5.0f, 0.0f);
        }
        t[f] = now_ms() - t0;
    }
    /* Frame 0 is the warm-up (it touches the buffer's pages first). */
    qsort(t + 1, (size_t)(frames - 1), sizeof t[0], cmp_double);
    printf("api_floor %.3f\n", t[1 + (frames - 1) / 2] * 1e6 / CALLS);
    free(buffer);
    return 0;
}
