/*
 * web_gl.h - the browser's GL: one WebGL 1 context on the page's canvas,
 * with gl4es (GL 1.x on WebGL) initialised on it.
 *
 * Both browser front ends (web_headless.c, web_shell.c) draw through it.
 * gl4es keeps its state for the one context it was initialised on, so a
 * program makes the context once and resizes the canvas for a new size
 * instead of making a second context.
 */
#ifndef SHADING_WEB_GL_H
#define SHADING_WEB_GL_H

#include <stdbool.h>
#include <stddef.h>

/* Makes the context current on the canvas "#canvas", its drawing buffer
 * w x h (the first call creates it and initialises gl4es).  False with a
 * reason when the browser gives no WebGL. */
bool sl_web_gl_open(int w, int h, char *err, size_t errlen);
/* The drawing buffer's size now (the canvas may have been resized). */
void sl_web_gl_size(int *w, int *h);

#endif
