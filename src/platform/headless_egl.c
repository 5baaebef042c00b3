/*
 * headless_egl.c - the EGL backend of headless.h, OSMesa's successor.
 *
 * Mesa 25.1 removed OSMesa.  This backend asks EGL for Mesa's surfaceless
 * platform (no window system, no device file: the same llvmpipe that
 * OSMesa drove), binds the desktop GL API and creates a
 * compatibility-profile context - the legacy calls of render.c need one.
 * The process links libEGL and glvnd's libOpenGL for its gl* symbols,
 * never libOSMesa as well (docs/design.md).
 *
 * What it draws into: a pbuffer surface (RGBA8, 24-bit depth), or else a
 * framebuffer object with RGBA8 colour and DEPTH_COMPONENT24
 * renderbuffers.  The pbuffer comes first because it is a window-system
 * buffer like OSMesa's: Mesa rasterizes those top-down and FBOs
 * bottom-up, which moves edge ties and interpolation rounding.  Measured
 * here (Mesa 22.3.6 llvmpipe) over the golden cases: the pbuffer is
 * byte-identical to OSMesa in every case; the FBO is within the golden
 * tolerance but not exact (fill: max 1 level in a few pixels; line mode:
 * up to 8 pixels of a line moved by one).  SL_EGL_TARGET=fbo forces the
 * FBO (the tests run the goldens both ways); the FBO is also the
 * fallback when no pbuffer config exists.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "platform/headless.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl/readback.h"
#include "platform/headless_common.h"

struct sl_headless {
    sl_headless_size size;        /* first (headless_common.h) */
    EGLDisplay dpy;
    EGLContext ctx;
    EGLSurface pbuffer;           /* or EGL_NO_SURFACE when drawing to the FBO */
    GLuint fbo, color, depth;
};

const char *sl_headless_backend(void)
{
    return "egl";
}

/* EGL errors as names: a person can look those up. */
static const char *egl_error_name(EGLint e)
{
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "an EGL error";
    }
}

static bool has_extension(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; p && (p = strstr(p, name)) != NULL; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

static sl_headless *fail(sl_headless *h, char *err, size_t errlen, const char *what)
{
    snprintf(err, errlen, "EGL headless context of %dx%d: %s (%s)", h->size.width,
             h->size.height, what, egl_error_name(eglGetError()));
    sl_headless_destroy(h);
    return NULL;
}

sl_headless *sl_headless_create(int width, int height, char *err, size_t errlen)
{
    sl_headless *h = sl_headless_alloc(sizeof *h, width, height, err, errlen);
    if (!h)
        return NULL;
    h->dpy = EGL_NO_DISPLAY;
    h->ctx = EGL_NO_CONTEXT;
    h->pbuffer = EGL_NO_SURFACE;
    const char *target = getenv("SL_EGL_TARGET");
    bool want_fbo = target && strcmp(target, "fbo") == 0;
    if (target && !want_fbo && strcmp(target, "pbuffer") != 0) {
        snprintf(err, errlen, "SL_EGL_TARGET '%.40s' is unknown: expected pbuffer or fbo", target);
        free(h);
        return NULL;
    }

    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
        return fail(h, err, errlen, "EGL_MESA_platform_surfaceless is missing (install libegl-mesa0)");
    /* An extension entry point: glvnd's libEGL does not export it, so it
     * is looked up (EGL_EXT_platform_base). */
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_platform_display)
        return fail(h, err, errlen, "eglGetPlatformDisplayEXT is missing");
    h->dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (h->dpy == EGL_NO_DISPLAY)
        return fail(h, err, errlen, "no surfaceless display");
    EGLint major, minor;
    if (!eglInitialize(h->dpy, &major, &minor)) {
        h->dpy = EGL_NO_DISPLAY;
        return fail(h, err, errlen, "eglInitialize failed");
    }
    if (!has_extension(eglQueryString(h->dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
        return fail(h, err, errlen, "EGL_KHR_surfaceless_context is missing");
    if (!eglBindAPI(EGL_OPENGL_API))
        return fail(h, err, errlen, "desktop OpenGL is not available through EGL");

    /* A pbuffer config with OSMesa's buffers; any desktop-GL config
     * will do for the FBO, which brings its own. */
    static const EGLint pbuffer_attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                           EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                           EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                           EGL_NONE};
    static const EGLint any_attrs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                       EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!want_fbo && (!eglChooseConfig(h->dpy, pbuffer_attrs, &config, 1, &count) || count < 1))
        want_fbo = true;
    if (want_fbo && (!eglChooseConfig(h->dpy, any_attrs, &config, 1, &count) || count < 1))
        return fail(h, err, errlen, "no EGL config for desktop OpenGL");
    /* Compatibility profile: glBegin, glLight, display lists and the rest
     * of the fixed-function pipeline are what the lab teaches. */
    static const EGLint ctx_attrs[] = {
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
    h->ctx = eglCreateContext(h->dpy, config, EGL_NO_CONTEXT, ctx_attrs);
    if (h->ctx == EGL_NO_CONTEXT)
        return fail(h, err, errlen, "cannot create a compatibility-profile context");
    if (!want_fbo) {
        const EGLint surface_attrs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        h->pbuffer = eglCreatePbufferSurface(h->dpy, config, surface_attrs);
        if (h->pbuffer == EGL_NO_SURFACE)
            return fail(h, err, errlen, "cannot create a pbuffer of that size");
        if (!eglMakeCurrent(h->dpy, h->pbuffer, h->pbuffer, h->ctx))
            return fail(h, err, errlen, "cannot make the context current on its pbuffer");
        glViewport(0, 0, width, height);
        return h;
    }
    if (!eglMakeCurrent(h->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, h->ctx))
        return fail(h, err, errlen, "cannot make the context current without a surface");

    GLint max_rb = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    if (width > max_rb || height > max_rb) {
        snprintf(err, errlen, "EGL headless context of %dx%d: larger than GL_MAX_RENDERBUFFER_SIZE %d",
                 width, height, (int)max_rb);
        sl_headless_destroy(h);
        return NULL;
    }
    glGenFramebuffers(1, &h->fbo);
    glGenRenderbuffers(1, &h->color);
    glGenRenderbuffers(1, &h->depth);
    glBindFramebuffer(GL_FRAMEBUFFER, h->fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, h->color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, h->color);
    glBindRenderbuffer(GL_RENDERBUFFER, h->depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, h->depth);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    GLenum gl_err = glGetError();
    if (status != GL_FRAMEBUFFER_COMPLETE || gl_err != GL_NO_ERROR) {
        snprintf(err, errlen,
                 "EGL headless context of %dx%d: framebuffer incomplete (status 0x%04x, GL error "
                 "0x%04x)",
                 width, height, (unsigned)status, (unsigned)gl_err);
        sl_headless_destroy(h);
        return NULL;
    }
    /* Draw and read through the FBO's only colour buffer, as OSMesa's
     * single buffer is drawn and read. */
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glViewport(0, 0, width, height);
    return h;
}

bool sl_headless_read(sl_headless *h, sl_image *out, char *err, size_t errlen)
{
    if (h->fbo)
        glBindFramebuffer(GL_READ_FRAMEBUFFER, h->fbo);
    return sl_read_rgb(0, 0, h->size.width, h->size.height, out, err, errlen);
}

void sl_headless_destroy(sl_headless *h)
{
    if (!h)
        return;
    if (h->ctx != EGL_NO_CONTEXT) {
        /* GL names belong to the context: delete them while it is current. */
        if (eglGetCurrentContext() == h->ctx && h->fbo) {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glDeleteFramebuffers(1, &h->fbo);
            if (h->color)
                glDeleteRenderbuffers(1, &h->color);
            if (h->depth)
                glDeleteRenderbuffers(1, &h->depth);
        }
        eglMakeCurrent(h->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(h->dpy, h->ctx);
    }
    if (h->pbuffer != EGL_NO_SURFACE)
        eglDestroySurface(h->dpy, h->pbuffer);
    /* The display is left initialized, not eglTerminate'd: EGL hands out
     * one display per platform and process, so the next create reuses
     * it, and terminating unloads Mesa's driver, after which the few
     * blocks the driver itself never frees are reported by LeakSanitizer
     * from an "unknown module" that no suppression can name. */
    eglReleaseThread();
    free(h);
}
