/* gl_entry.h - the GL entry points past 1.1 that the lab calls.  Windows'
 * opengl32.dll exports GL 1.1 only: the rest is asked of the driver with
 * wglGetProcAddress once a context is current, and a driver may lack it
 * (then sl_gl_has_buffers is false and the callers draw another way).
 * Elsewhere libGL exports them all and these are the plain calls.  Also
 * the GL 1.2 names mingw's gl.h lacks. */
#ifndef SHADING_GL_ENTRY_H
#define SHADING_GL_ENTRY_H

#include <GL/gl.h>
#include <stdbool.h>
#include <stddef.h>

#ifndef GL_RESCALE_NORMAL
#define GL_RESCALE_NORMAL 0x803A /* GL 1.2 */
#endif

/* True when buffer objects (GL 1.5) can be used in the current context. */
bool sl_gl_has_buffers(void);

/* glGenBuffers, glBindBuffer, glBufferData, glDeleteBuffers; only when
 * sl_gl_has_buffers. */
void sl_gl_gen_buffers(GLsizei n, GLuint *buffers);
void sl_gl_bind_buffer(GLenum target, GLuint buffer);
void sl_gl_buffer_data(GLenum target, ptrdiff_t size, const void *data, GLenum usage);
void sl_gl_delete_buffers(GLsizei n, const GLuint *buffers);

/* glWindowPos2i (GL 1.4): the raster position in window pixels.  Without
 * it, the GL 1.0 way: glRasterPos at the viewport's corner under identity
 * matrices, then a glBitmap that draws nothing and moves it. */
void sl_gl_window_pos(GLint x, GLint y);

#endif
