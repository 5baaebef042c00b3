/* glut_shell.c - the freeglut window (see glut_shell.h).  Also builds
 * against classic GLUT (SL_CLASSIC_GLUT: Apple's framework, or freeglut's
 * plain GL/glut.h, which the build compiles as a check): without
 * freeglut's extensions the window data is a file-scope pointer, the main
 * loop never returns (q exits from sl_shell_quit) and the close button
 * ends the process without a word to the app. */
#define GL_GLEXT_PROTOTYPES 1
#include "platform/glut_shell.h"

#if defined(SL_CLASSIC_GLUT) && defined(__APPLE__)
#include <GLUT/glut.h>
#elif defined(SL_CLASSIC_GLUT)
#include <GL/glut.h>
#else
#include <GL/freeglut.h>
#endif
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

/* freeglut_ext.h's names: glutSetWindowData, glutSetOption,
 * glutLeaveMainLoop, glutCloseFunc. */
#if defined(GLUT_ACTION_ON_WINDOW_CLOSE)
#define SL_FREEGLUT_EXT 1
#else
#define SL_FREEGLUT_EXT 0
#endif

#include "core/lab/mouse.h"
#include "core/state/state.h"

/* What the callbacks need, reached through freeglut's window data
 * (glutSetWindowData), so there are no file-scope globals. */
typedef struct shell {
    sl_shell_hooks hooks;
    sl_mouse mouse;
    bool app_drag; /* the app took the left press */
    int h;         /* the window's height: GLUT's y is from the top */
} shell;

#if SL_FREEGLUT_EXT
static shell *shell_of_window(void)
{
    return glutGetWindowData();
}
#else
/* Classic GLUT's callbacks carry no pointer of the app's: the one
 * file-scope variable GLUT forces. */
static shell *the_shell;
static shell *shell_of_window(void)
{
    return the_shell;
}
#endif

static void on_display(void)
{
    shell *s = shell_of_window();
    if (s)
        s->hooks.draw(s->hooks.app);
}

static void on_keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    shell *s = shell_of_window();
    if (!s)
        return;
    /* Shift+Tab arrives as Tab with Shift held where it arrives at all:
     * X11 sends it as the keysym ISO_Left_Tab, which freeglut hands to no
     * callback (XLookupString gives it no text, and freeglut's table of
     * special keys has no entry for it), so Ctrl+Tab, which arrives as
     * Tab with Ctrl held, does the same everywhere. */
    if (key == SL_KEY_TAB && (glutGetModifiers() & (GLUT_ACTIVE_SHIFT | GLUT_ACTIVE_CTRL)))
        s->hooks.key(s->hooks.app, SL_KEY_SHIFT_TAB);
    else
        s->hooks.key(s->hooks.app, key);
}

static void on_special(int key, int x, int y)
{
    (void)x;
    (void)y;
    shell *s = shell_of_window();
    if (!s)
        return;
    /* Shift+arrows move the light, Ctrl+arrows turn finely (lab.h);
     * plain arrows turn the model. */
    int mods = glutGetModifiers();
    int set = mods & GLUT_ACTIVE_SHIFT ? 1 : mods & GLUT_ACTIVE_CTRL ? 2 : 0;
    static const int arrows[3][4] = {
        {SL_KEY_LEFT, SL_KEY_RIGHT, SL_KEY_UP, SL_KEY_DOWN},
        {SL_KEY_SHIFT_LEFT, SL_KEY_SHIFT_RIGHT, SL_KEY_SHIFT_UP, SL_KEY_SHIFT_DOWN},
        {SL_KEY_CTRL_LEFT, SL_KEY_CTRL_RIGHT, SL_KEY_CTRL_UP, SL_KEY_CTRL_DOWN},
    };
    int code = -1;
    switch (key) {
    case GLUT_KEY_LEFT: code = arrows[set][0]; break;
    case GLUT_KEY_RIGHT: code = arrows[set][1]; break;
    case GLUT_KEY_UP: code = arrows[set][2]; break;
    case GLUT_KEY_DOWN: code = arrows[set][3]; break;
    case GLUT_KEY_PAGE_DOWN: code = SL_KEY_PAGE_DOWN; break;
    case GLUT_KEY_PAGE_UP: code = SL_KEY_PAGE_UP; break;
    default: break; /* the lab has no other special keys */
    }
    if (code >= 0)
        s->hooks.key(s->hooks.app, code);
}

static void send_keys(shell *s, const int *keys, int n)
{
    for (int i = 0; i < n; i++)
        s->hooks.key(s->hooks.app, keys[i]);
}

static void on_mouse(int button, int state, int x, int y)
{
    shell *s = shell_of_window();
    if (!s)
        return;
    int gy = s->h - 1 - y;
    /* freeglut reports the wheel as buttons 3 (away from the user) and 4
     * when no wheel callback is set; one key per click. */
    if (button == 3 || button == 4) {
        if (state == GLUT_DOWN) {
            int key = sl_mouse_wheel_key(button == 3 ? 1 : -1);
            s->hooks.key(s->hooks.app, key);
        }
        return;
    }
    if (state == GLUT_UP) {
        if (s->app_drag && s->hooks.release)
            s->hooks.release(s->hooks.app);
        s->app_drag = false;
        sl_mouse_release(&s->mouse);
        return;
    }
    /* The modifiers are read at the press: GLUT gives them only in a
     * button or key callback, never during the motion. */
    bool shift = (glutGetModifiers() & GLUT_ACTIVE_SHIFT) != 0;
    sl_drag drag = SL_DRAG_NONE;
    switch (button) {
    case GLUT_LEFT_BUTTON:
        if (s->hooks.press && s->hooks.press(s->hooks.app, x, gy, shift)) {
            s->app_drag = true;
            return;
        }
        drag = shift ? SL_DRAG_TURN_FINE : SL_DRAG_TURN;
        break;
    case GLUT_RIGHT_BUTTON: drag = SL_DRAG_LIGHT; break;
    case GLUT_MIDDLE_BUTTON: drag = SL_DRAG_ORBIT; break;
    default: return;
    }
    sl_mouse_press(&s->mouse, drag, x, y);
}

static void on_motion(int x, int y)
{
    shell *s = shell_of_window();
    if (!s)
        return;
    if (s->app_drag) {
        if (s->hooks.drag)
            s->hooks.drag(s->hooks.app, x, s->h - 1 - y);
        return;
    }
    int keys[SL_MOUSE_MAX_KEYS];
    send_keys(s, keys, sl_mouse_move(&s->mouse, x, y, keys, SL_MOUSE_MAX_KEYS));
}

static void on_reshape(int w, int h)
{
    shell *s = shell_of_window();
    if (!s)
        return;
    /* A window may be 0 pixels high for a moment while it is resized:
     * the projection and the layout take 0 as 1, glViewport accepts 0. */
    s->h = h > 0 ? h : 0;
    s->hooks.resize(s->hooks.app, w > 0 ? w : 0, s->h);
}

#if SL_FREEGLUT_EXT
static void on_close(void)
{
    shell *s = shell_of_window();
    if (s && s->hooks.closing)
        s->hooks.closing(s->hooks.app);
}
#endif

static void on_timer(int value)
{
    (void)value;
    /* The window may be gone when a message's timer fires after q. */
    if (glutGetWindow() != 0)
        glutPostRedisplay();
}

bool sl_shell_open(const char *argv0, int w, int h, const char *title, const sl_shell_hooks *hk,
                   char *err, size_t errlen)
{
#if defined(_WIN32)
    /* Windows has no DISPLAY: every desktop session can open a window. */
    const char *display = "the desktop";
#else
    const char *display = getenv("DISPLAY");
    if (!display || !*display) {
        snprintf(err, errlen, "no display (DISPLAY is unset): expected an X display; "
                              "shading-render draws the same pictures into PNGs without one");
        return false;
    }
#endif
    static shell sh; /* static for its lifetime, reached only through window data */
    sh.hooks = *hk;
    sh.h = h;
    int gargc = 1;
    char *gargv[] = {(char *)argv0, NULL};
    glutInit(&gargc, gargv);
#if SL_FREEGLUT_EXT
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
#endif
    /* GLUT_STENCIL for the depth buffer's sake: GLX sorts configs by
     * larger depth first, so GLUT_DEPTH alone gets llvmpipe's 32-bit depth,
     * while with a stencil it is 24 bits as in the headless context.  Line
     * mode draws each shared edge twice at equal depths, and which copy wins
     * depends on the depth buffer's precision: with 32 bits the window and
     * shading-render disagreed on 24 pixels of flat line mode. */
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(w, h);
    if (glutCreateWindow(title) <= 0) {
        snprintf(err, errlen, "cannot open a window on display '%.60s'", display);
        return false;
    }
#if SL_FREEGLUT_EXT
    glutSetWindowData(&sh);
#else
    the_shell = &sh;
#endif
    glutDisplayFunc(on_display);
    glutReshapeFunc(on_reshape);
    glutKeyboardFunc(on_keyboard);
    glutSpecialFunc(on_special);
    glutMouseFunc(on_mouse);
    glutMotionFunc(on_motion);
#if SL_FREEGLUT_EXT
    glutCloseFunc(on_close);
#endif
    return true;
}

void sl_shell_run(void)
{
    glutMainLoop();
}

void sl_shell_quit(void)
{
#if SL_FREEGLUT_EXT
    glutLeaveMainLoop();
#else
    /* glutMainLoop never returns: free the GL objects as the close
     * button would, then end here with the app's status. */
    shell *s = shell_of_window();
    if (s && s->hooks.closing)
        s->hooks.closing(s->hooks.app);
    exit(s && s->hooks.status ? *s->hooks.status : EXIT_SUCCESS);
#endif
}

void sl_shell_redraw(void)
{
    glutPostRedisplay();
}

void sl_shell_redraw_after(double ms)
{
    glutTimerFunc(ms < 1.0 ? 1u : (unsigned)(ms + 1.0), on_timer, 0);
}

void sl_shell_title(const char *title)
{
    glutSetWindowTitle(title);
}

void sl_shell_swap(void)
{
    glutSwapBuffers();
}

void sl_shell_describe(char *buf, size_t len)
{
    GLint depth_bits = 0, stencil_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
    snprintf(buf, len, "renderer=%s depth_bits=%d stencil_bits=%d",
             (const char *)glGetString(GL_RENDERER), (int)depth_bits, (int)stencil_bits);
}
