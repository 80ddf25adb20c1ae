/*
 * The library half of call_floor.c: a function that stores a vertex, reached through
 * the PLT as glVertex3f is. Built as a shared library by benches/mesa_ratio.rs.
 */
#include <stddef.h>

struct vertex {
    float x, y, z, w;
};

static struct vertex *store;
static size_t stored, capacity;

void floor_begin(struct vertex *buffer, size_t n)
{
    store = buffer;
    capacity = n;
    stored = 0;
}

void floor_vertex3f(float x, float y, float z)
{
    if (stored < capacity) {
        struct vertex v = {x, y, z, 1.0f};
        store[stored++] = v;
    }
}
