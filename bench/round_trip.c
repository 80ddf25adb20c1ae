/*
 * How long a cache line takes to go from one CPU to another and back, now: two threads,
 * pinned to CPUs 0 and 1, hand a flag to each other in turn; prints ns per round trip
 * (or "-" with fewer than two CPUs). benches/mesa_ratio.rs runs it before each litgl
 * run: on the project's VM it took ~135 ns most of the time and ~500 ns in spells when
 * the host ran the two vCPUs far apart, in which litgl's recording thread, whose
 * vertices the shading thread reads, is slowed (assembly::RunBuffers).
 */
#define _GNU_SOURCE
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

#define TRIPS 100000

static _Alignas(128) atomic_int turn;

static int pin(int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    return pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

static void *other(void *unused)
{
    int i;
    (void)unused;
    pin(1);
    for (i = 0; i < TRIPS; i++) {
        while (atomic_load_explicit(&turn, memory_order_acquire) != 1)
            ;
        atomic_store_explicit(&turn, 0, memory_order_release);
    }
    return NULL;
}

int main(void)
{
    pthread_t t;
    struct timespec a, b;
    int i;
    if (sysconf(_SC_NPROCESSORS_ONLN) < 2 || pin(0) != 0) {
        printf("round_trip -\n");
        return 0;
    }
    if (pthread_create(&t, NULL, other, NULL) != 0)
        return 2;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (i = 0; i < TRIPS; i++) {
        atomic_store_explicit(&turn, 1, memory_order_release);
        while (atomic_load_explicit(&turn, memory_order_acquire) != 0)
            ;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    pthread_join(t, NULL);
    printf("round_trip %.1f\n",
           ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / TRIPS);
    return 0;
}
