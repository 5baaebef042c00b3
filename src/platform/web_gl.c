/* web_gl.c - the WebGL context and gl4es's start (web_gl.h). */
#include "platform/web_gl.h"

#include <emscripten.h>
#include <emscripten/html5.h>
#include <gl4esinit.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

/* Emscripten's libGL defines it; 3.1.6 declares it in no header. */
void *emscripten_GetProcAddress(const char *name);

static const char canvas[] = "#canvas";

/* Emscripten's file system starts with umask 0777, so every file the lab
 * wrote (file_write.c gives a file 0666 & ~umask) had mode 000 and the page
 * could not read it back.  022 is what a shell gives. */
__attribute__((constructor)) static void usual_umask(void)
{
    umask(022);
}

static void main_fb_size(int *w, int *h)
{
    sl_web_gl_size(w, h);
}

void sl_web_gl_size(int *w, int *h)
{
    if (emscripten_get_canvas_element_size(canvas, w, h) != EMSCRIPTEN_RESULT_SUCCESS)
        *w = *h = 0;
}

bool sl_web_gl_open(int w, int h, char *err, size_t errlen)
{
    static EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx;
    if (emscripten_set_canvas_element_size(canvas, w, h) != EMSCRIPTEN_RESULT_SUCCESS) {
        snprintf(err, errlen, "the page has no canvas '%s' to draw in", canvas);
        return false;
    }
    if (ctx)
        return emscripten_webgl_make_context_current(ctx) == EMSCRIPTEN_RESULT_SUCCESS;
    EmscriptenWebGLContextAttributes a;
    emscripten_webgl_init_context_attributes(&a);
    /* As the native contexts: no multisampling (docs/design.md compares
     * pictures pixel by pixel), a depth buffer, an opaque colour buffer
     * that keeps its pixels until they are read back. */
    a.alpha = false;
    a.depth = true;
    a.stencil = false;
    a.antialias = false;
    a.premultipliedAlpha = false;
    a.preserveDrawingBuffer = true;
    a.majorVersion = 1;
    a.minorVersion = 0;
    ctx = emscripten_webgl_create_context(canvas, &a);
    if (ctx <= 0 || emscripten_webgl_make_context_current(ctx) != EMSCRIPTEN_RESULT_SUCCESS) {
        snprintf(err, errlen, "this browser gives no WebGL 1 context (WebGL disabled, or no GPU "
                              "or software renderer)");
        ctx = 0;
        return false;
    }
    /* gl4es looks up the WebGL functions through the browser's
     * GetProcAddress; without it, its extension probe finds no FBOs.  Its
     * start-up banner would land in --stats' standard output. */
    setenv("LIBGL_NOBANNER", "1", 0);
    set_getprocaddress(emscripten_GetProcAddress);
    set_getmainfbsize(main_fb_size);
    initialize_gl4es();
    return true;
}
