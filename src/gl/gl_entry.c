/* gl_entry.c - GL entry points past 1.1 (see gl_entry.h). */
#define GL_GLEXT_PROTOTYPES 1
#include "gl/gl_entry.h"

#include <GL/glext.h>

#if defined(_WIN32)
#include <windows.h>
#endif

#if defined(_WIN32)
/* The driver's functions, asked for once: opengl32.dll has one context
 * here (the lab's window), and wglGetProcAddress answers for the current
 * one.  File-scope because GL itself is: the pointers are the driver's. */
static struct {
    bool asked;
    PFNGLGENBUFFERSPROC gen_buffers;
    PFNGLBINDBUFFERPROC bind_buffer;
    PFNGLBUFFERDATAPROC buffer_data;
    PFNGLDELETEBUFFERSPROC delete_buffers;
    PFNGLWINDOWPOS2IPROC window_pos;
} gl;

/* wglGetProcAddress's answer, with the values some drivers give for "no"
 * (1, 2, 3, -1) taken as NULL, as the OpenGL wiki advises. */
static PROC lookup(const char *name)
{
    PROC p = wglGetProcAddress(name);
    intptr_t v = (intptr_t)p;
    return v == 0 || v == 1 || v == 2 || v == 3 || v == -1 ? NULL : p;
}

static void ask(void)
{
    if (gl.asked || !wglGetCurrentContext())
        return;
    gl.asked = true;
    /* The casts go through void (*)(void): PROC and the PFN types are
     * both function pointers, which C lets one convert between. */
    gl.gen_buffers = (PFNGLGENBUFFERSPROC)(void (*)(void))lookup("glGenBuffers");
    gl.bind_buffer = (PFNGLBINDBUFFERPROC)(void (*)(void))lookup("glBindBuffer");
    gl.buffer_data = (PFNGLBUFFERDATAPROC)(void (*)(void))lookup("glBufferData");
    gl.delete_buffers = (PFNGLDELETEBUFFERSPROC)(void (*)(void))lookup("glDeleteBuffers");
    gl.window_pos = (PFNGLWINDOWPOS2IPROC)(void (*)(void))lookup("glWindowPos2i");
    if (!gl.gen_buffers || !gl.bind_buffer || !gl.buffer_data || !gl.delete_buffers)
        gl.gen_buffers = NULL;
}

bool sl_gl_has_buffers(void)
{
    ask();
    return gl.gen_buffers != NULL;
}

void sl_gl_gen_buffers(GLsizei n, GLuint *buffers)
{
    gl.gen_buffers(n, buffers);
}

void sl_gl_bind_buffer(GLenum target, GLuint buffer)
{
    gl.bind_buffer(target, buffer);
}

void sl_gl_buffer_data(GLenum target, ptrdiff_t size, const void *data, GLenum usage)
{
    gl.buffer_data(target, (GLsizeiptr)size, data, usage);
}

void sl_gl_delete_buffers(GLsizei n, const GLuint *buffers)
{
    if (gl.delete_buffers)
        gl.delete_buffers(n, buffers);
}

static bool has_window_pos(void)
{
    ask();
    return gl.window_pos != NULL;
}

static void window_pos(GLint x, GLint y)
{
    gl.window_pos(x, y);
}
#else
bool sl_gl_has_buffers(void)
{
    return true;
}

void sl_gl_gen_buffers(GLsizei n, GLuint *buffers)
{
    glGenBuffers(n, buffers);
}

void sl_gl_bind_buffer(GLenum target, GLuint buffer)
{
    glBindBuffer(target, buffer);
}

void sl_gl_buffer_data(GLenum target, ptrdiff_t size, const void *data, GLenum usage)
{
    glBufferData(target, (GLsizeiptr)size, data, usage);
}

void sl_gl_delete_buffers(GLsizei n, const GLuint *buffers)
{
    glDeleteBuffers(n, buffers);
}

static bool has_window_pos(void)
{
    return true;
}

static void window_pos(GLint x, GLint y)
{
    glWindowPos2i(x, y);
}
#endif

void sl_gl_window_pos(GLint x, GLint y)
{
    if (has_window_pos()) {
        window_pos(x, y);
        return;
    }
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glRasterPos2f(-1.0f, -1.0f); /* the viewport's lower left corner */
    glBitmap(0, 0, 0.0f, 0.0f, (GLfloat)(x - vp[0]), (GLfloat)(y - vp[1]), NULL);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}
