/*
 * A GL that draws nothing: every entry point bench.c calls, each returning at once.
 * bench.c linked against it times the program's own work per scene (its loops, its sin
 * and cos, and the calls through the PLT), the part of every litgl and Mesa time that no
 * GL implementation can take away. Built as a shared library by benches/mesa_ratio.rs.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>

void glBegin(GLenum mode) { (void)mode; }
void glEnd(void) {}
void glClear(GLbitfield mask) { (void)mask; }
void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a)
{
    (void)r, (void)g, (void)b, (void)a;
}
void glColor3f(GLfloat r, GLfloat g, GLfloat b) { (void)r, (void)g, (void)b; }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { (void)x, (void)y, (void)z; }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { (void)x, (void)y, (void)z; }
void glEnable(GLenum cap) { (void)cap; }
void glEnableClientState(GLenum array) { (void)array; }
void glDisableClientState(GLenum array) { (void)array; }
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *p)
{
    (void)size, (void)type, (void)stride, (void)p;
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *p)
{
    (void)type, (void)stride, (void)p;
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *indices)
{
    (void)mode, (void)count, (void)type, (void)indices;
}
void glFinish(void) {}
void glMatrixMode(GLenum mode) { (void)mode; }
void glLoadIdentity(void) {}
void glPushMatrix(void) {}
void glPopMatrix(void) {}
void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    (void)l, (void)r, (void)b, (void)t, (void)n, (void)f;
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { (void)x, (void)y, (void)z; }
void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z)
{
    (void)a, (void)x, (void)y, (void)z;
}
void glLightf(GLenum light, GLenum pname, GLfloat v) { (void)light, (void)pname, (void)v; }
void glLightfv(GLenum light, GLenum pname, const GLfloat *v)
{
    (void)light, (void)pname, (void)v;
}
void glLightModeli(GLenum pname, GLint v) { (void)pname, (void)v; }
void glMaterialf(GLenum face, GLenum pname, GLfloat v) { (void)face, (void)pname, (void)v; }
void glMaterialfv(GLenum face, GLenum pname, const GLfloat *v)
{
    (void)face, (void)pname, (void)v;
}

/* Any non-null handle will do: bench.c only passes it back. */
static int context;

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depth, GLint stencil, GLint accum,
                                     OSMesaContext share)
{
    (void)format, (void)depth, (void)stencil, (void)accum, (void)share;
    return (OSMesaContext)&context;
}
GLboolean OSMesaMakeCurrent(OSMesaContext c, void *buffer, GLenum type, GLsizei w, GLsizei h)
{
    (void)c, (void)buffer, (void)type, (void)w, (void)h;
    return GL_TRUE;
}
void OSMesaDestroyContext(OSMesaContext c) { (void)c; }
