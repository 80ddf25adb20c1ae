/* bench.c: litgl's performance benchmark. One source, built against litgl and against
 * Mesa's libOSMesa; benches/mesa_ratio.rs builds both, runs them in turn and prints
 * the ratios. GL 1.x and the OSMesa API only.
 *
 * Usage: bench SCENE [OUT.pam]
 * Prints "SCENE ms_per_frame" (or "SCENE ns_per_call" for the API overhead scene):
 * one warm-up frame, then the median of 9 frames, each ended by glFinish. With OUT.pam
 * the last frame's image is written there, so the runner can check that litgl and Mesa
 * drew the same pixels.
 *
 * Scenes:
 *   sphere_tris_1, sphere_strip_1, sphere_tris_8, sphere_strip_8
 *       a lit sphere of 200,000 triangles through glBegin/glEnd (glNormal3f,
 *       glVertex3f), 256x256, smooth; GL_TRIANGLES or GL_TRIANGLE_STRIP; 1 directional
 *       light, or 8 lights (positional with attenuation, two spotlights, specular, local
 *       viewer, two-sided lighting).
 *   elements_1, elements_8
 *       the same sphere (as GL_TRIANGLES, 1 light or 8) through glVertexPointer,
 *       glNormalPointer and one glDrawElements of unsigned int indices.
 *   fill_front_to_back, fill_back_to_front
 *       16 overlapping full-screen lit quads at 1920x1080 with the depth test.
 *   lecture
 *       512x512: lit spheres, tori and cones (about 20,000 triangles), 60 frames with a
 *       rotating modelview; reports ms per frame.
 *   api_offscreen, api_degenerate
 *       about a million glVertex3f calls of triangles outside the view volume, or of
 *       zero-area triangles; reports ns per call.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define PI 3.14159265358979323846

static int W, H;
static unsigned char *buf;
static OSMesaContext ctx;

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static void begin(int w, int h)
{
    W = w;
    H = h;
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    buf = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "no context\n");
        exit(2);
    }
}

static void write_pam(const char *path)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    fwrite(buf, 4, (size_t)W * (size_t)H, f);
    fclose(f);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* ---- the sphere -------------------------------------------------------------------- */

/* 250 stacks x 400 slices = 200,000 triangles (100,000 quads). */
#define STACKS 250
#define SLICES 400
static float *sphere_pos; /* (STACKS+1) x (SLICES+1) points on the unit sphere */

static void sphere_init(void)
{
    int i, j;
    sphere_pos = (float *)malloc(sizeof(float) * 3 * (STACKS + 1) * (SLICES + 1));
    for (i = 0; i <= STACKS; i++) {
        double t = PI * i / STACKS;
        for (j = 0; j <= SLICES; j++) {
            double p = 2 * PI * j / SLICES;
            float *v = sphere_pos + 3 * (i * (SLICES + 1) + j);
            v[0] = (float)(sin(t) * cos(p));
            v[1] = (float)(sin(t) * sin(p));
            v[2] = (float)cos(t);
        }
    }
}

static void sphere_vertex(int i, int j)
{
    const float *v = sphere_pos + 3 * (i * (SLICES + 1) + j);
    glNormal3f(v[0], v[1], v[2]);
    glVertex3f(v[0], v[1], v[2]);
}

static void sphere_triangles(void)
{
    int i, j;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < STACKS; i++)
        for (j = 0; j < SLICES; j++) {
            sphere_vertex(i, j);
            sphere_vertex(i + 1, j);
            sphere_vertex(i + 1, j + 1);
            sphere_vertex(i, j);
            sphere_vertex(i + 1, j + 1);
            sphere_vertex(i, j + 1);
        }
    glEnd();
}

static void sphere_strips(void)
{
    int i, j;
    for (i = 0; i < STACKS; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= SLICES; j++) {
            sphere_vertex(i, j);
            sphere_vertex(i + 1, j);
        }
        glEnd();
    }
}

/* The sphere's triangles as indices into sphere_pos (the normals are the positions). */
static GLuint *sphere_index;

static void sphere_index_init(void)
{
    int i, j, k = 0;
    sphere_index = (GLuint *)malloc(sizeof(GLuint) * 6 * STACKS * SLICES);
    for (i = 0; i < STACKS; i++)
        for (j = 0; j < SLICES; j++) {
            GLuint a = (GLuint)(i * (SLICES + 1) + j), b = a + SLICES + 1;
            sphere_index[k++] = a;
            sphere_index[k++] = b;
            sphere_index[k++] = b + 1;
            sphere_index[k++] = a;
            sphere_index[k++] = b + 1;
            sphere_index[k++] = a + 1;
        }
}

static void sphere_elements(void)
{
    glVertexPointer(3, GL_FLOAT, 0, sphere_pos);
    glNormalPointer(GL_FLOAT, 0, sphere_pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glDrawElements(GL_TRIANGLES, 6 * STACKS * SLICES, GL_UNSIGNED_INT, sphere_index);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
}

static void lights(int eight)
{
    static const GLfloat white[4] = {1, 1, 1, 1}, dir[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1}, back[4] = {0.2f, 0.3f, 0.9f, 1};
    int i;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    if (!eight)
        return;
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
    for (i = 1; i < 8; i++) {
        GLfloat pos[4], col[4];
        double a = 2 * PI * i / 7;
        pos[0] = (GLfloat)(3 * cos(a));
        pos[1] = (GLfloat)(3 * sin(a));
        pos[2] = (GLfloat)(1.5 + 0.2 * i);
        pos[3] = 1;
        col[0] = (GLfloat)(0.3 + 0.1 * (i % 3));
        col[1] = (GLfloat)(0.2 + 0.1 * (i % 4));
        col[2] = (GLfloat)(0.25 + 0.08 * i);
        col[3] = 1;
        glEnable(GL_LIGHT0 + i);
        glLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, col);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, white);
        glLightf(GL_LIGHT0 + i, GL_LINEAR_ATTENUATION, 0.1f);
        glLightf(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.02f);
        if (i <= 2) {
            GLfloat d[3];
            d[0] = -pos[0];
            d[1] = -pos[1];
            d[2] = -pos[2];
            glLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, d);
            glLightf(GL_LIGHT0 + i, GL_SPOT_CUTOFF, 30.0f);
            glLightf(GL_LIGHT0 + i, GL_SPOT_EXPONENT, 8.0f);
        }
    }
}

/* strip: 0 triangles, 1 strips, 2 glDrawElements. */
static void sphere_scene(int strip, int eight)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    lights(eight);
    glTranslatef(0, 0, -4.0f);
    glRotatef(20.0f, 1, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (strip == 2)
        sphere_elements();
    else if (strip)
        sphere_strips();
    else
        sphere_triangles();
}

/* ---- fill -------------------------------------------------------------------------- */

static void fill_scene(int back_to_front)
{
    static const GLfloat dir[4] = {0, 0, 1, 0};
    int q;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    for (q = 0; q < 16; q++) {
        int k = back_to_front ? q : 15 - q;
        float z = 0.9f - 0.1f * (float)k;
        glColor3f(0.2f + 0.05f * (float)k, 0.5f, 1.0f - 0.05f * (float)k);
        glVertex3f(-1, -1, z);
        glVertex3f(1, -1, z);
        glVertex3f(1, 1, z);
        glVertex3f(-1, 1, z);
    }
    glEnd();
}

/* ---- lecture scene ----------------------------------------------------------------- */

static void solid_sphere(float r, int st, int sl)
{
    int i, j;
    for (i = 0; i < st; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sl; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                double t = PI * (i + k) / st, p = 2 * PI * j / sl;
                float x = (float)(sin(t) * cos(p)), y = (float)(sin(t) * sin(p)), z = (float)cos(t);
                glNormal3f(x, y, z);
                glVertex3f(r * x, r * y, r * z);
            }
        }
        glEnd();
    }
}

static void torus(float R, float r, int sides, int rings)
{
    int i, j, k;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            for (k = 0; k < 2; k++) {
                double u = 2 * PI * (i + k) / rings, v = 2 * PI * j / sides;
                float cx = (float)cos(u), cy = (float)sin(u);
                float nx = (float)(cos(v) * cx), ny = (float)(cos(v) * cy), nz = (float)sin(v);
                glNormal3f(nx, ny, nz);
                glVertex3f((R + r * (float)cos(v)) * cx, (R + r * (float)cos(v)) * cy, r * nz);
            }
        }
        glEnd();
    }
}

static void cone(float r, float h, int sl, int st)
{
    int i, j;
    float s = r / sqrtf(r * r + h * h), c = h / sqrtf(r * r + h * h);
    for (i = 0; i < st; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sl; j++) {
            double p = 2 * PI * j / sl;
            float x = (float)cos(p), y = (float)sin(p);
            float r0 = r * (1 - (float)i / st), r1 = r * (1 - (float)(i + 1) / st);
            glNormal3f(x * c, y * c, s);
            glVertex3f(r0 * x, r0 * y, h * (float)i / st);
            glVertex3f(r1 * x, r1 * y, h * (float)(i + 1) / st);
        }
        glEnd();
    }
}

static void lecture_frame(int frame)
{
    static const GLfloat pos0[4] = {2, 3, 4, 0}, pos1[4] = {-3, 1, 2, 1};
    static const GLfloat red[4] = {0.8f, 0.2f, 0.2f, 1}, green[4] = {0.2f, 0.7f, 0.3f, 1};
    static const GLfloat blue[4] = {0.2f, 0.3f, 0.8f, 1}, spec[4] = {1, 1, 1, 1};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glTranslatef(0, 0, -7);
    glRotatef(6.0f * (float)frame, 0.3f, 1, 0.1f);
    glPushMatrix();
    glTranslatef(-1.6f, 0.8f, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    solid_sphere(1.0f, 40, 60);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.5f, 0.8f, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, green);
    torus(0.8f, 0.3f, 30, 60);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0, -1.4f, 0);
    glRotatef(-90, 1, 0, 0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    cone(1.0f, 1.8f, 60, 20);
    glPopMatrix();
}

/* ---- API overhead ------------------------------------------------------------------ */

#define API_CALLS 1000002

static void api_scene(int degenerate)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (i = 0; i < API_CALLS; i++) {
        float f = (float)(i % 3);
        if (degenerate)
            glVertex3f(0.25f, 0.25f, 0.0f);
        else
            glVertex3f(5.0f + f, 5.0f, 0.0f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *scene = argc > 1 ? argv[1] : "sphere_tris_1";
    double t[10];
    int frames = 10, f;
    int lecture = strcmp(scene, "lecture") == 0;
    int api = strncmp(scene, "api_", 4) == 0;
    if (strncmp(scene, "fill", 4) == 0)
        begin(1920, 1080);
    else if (lecture)
        begin(512, 512);
    else
        begin(256, 256);
    sphere_init();
    sphere_index_init();
    for (f = 0; f < frames; f++) {
        double t0 = now_ms();
        if (strcmp(scene, "sphere_tris_1") == 0)
            sphere_scene(0, 0);
        else if (strcmp(scene, "sphere_strip_1") == 0)
            sphere_scene(1, 0);
        else if (strcmp(scene, "sphere_tris_8") == 0)
            sphere_scene(0, 1);
        else if (strcmp(scene, "sphere_strip_8") == 0)
            sphere_scene(1, 1);
        else if (strcmp(scene, "elements_1") == 0)
            sphere_scene(2, 0);
        else if (strcmp(scene, "elements_8") == 0)
            sphere_scene(2, 1);
        else if (strcmp(scene, "fill_front_to_back") == 0)
            fill_scene(0);
        else if (strcmp(scene, "fill_back_to_front") == 0)
            fill_scene(1);
        else if (lecture) {
            /* 60 frames make one measurement; the per-frame time is reported. */
            int k;
            for (k = 0; k < 60; k++) {
                lecture_frame(k);
                glFinish();
            }
        } else if (strcmp(scene, "api_offscreen") == 0)
            api_scene(0);
        else if (strcmp(scene, "api_degenerate") == 0)
            api_scene(1);
        else {
            fprintf(stderr, "unknown scene %s\n", scene);
            return 2;
        }
        glFinish();
        t[f] = now_ms() - t0;
    }
    /* Frame 0 is the warm-up. */
    qsort(t + 1, (size_t)(frames - 1), sizeof t[0], cmp_double);
    if (api)
        printf("%s %.3f\n", scene, t[1 + (frames - 1) / 2] * 1e6 / API_CALLS);
    else
        printf("%s %.3f\n", scene, t[1 + (frames - 1) / 2] / (lecture ? 60.0 : 1.0));
    if (argc > 2)
        write_pam(argv[2]);
    OSMesaDestroyContext(ctx);
    return 0;
}
