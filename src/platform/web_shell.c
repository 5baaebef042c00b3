/*
 * web_shell.c - glut_shell.h in a web page: the lab's window is the page's
 * canvas, which fills the browser window, and the browser's events become
 * the same key codes as freeglut's (glut_shell.c), so keys, drags and the
 * wheel do what they do natively and --keys replays them.
 *
 * Emscripten's callbacks carry a user pointer, but sl_shell_redraw and the
 * others take none (GLUT's keep their window in a global of GLUT's): the
 * one shell of the page is a file-scope pointer, set once by sl_shell_open.
 */
#include "platform/glut_shell.h"

#include <GL/gl.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <stdio.h>
#include <string.h>

#include "core/lab/mouse.h"
#include "core/state/state.h"
#include "platform/web_gl.h"

typedef struct shell {
    sl_shell_hooks hooks;
    sl_mouse mouse;
    bool app_drag;     /* the app took the left press */
    bool dirty;        /* a frame is due */
    double due_ms;     /* a frame is due then (0: none) */
    double wheel;      /* wheel pixels not yet a notch */
    int w, h;
} shell;

static shell *the_shell;

static int arrow_code(const char *key, bool shift, bool ctrl)
{
    static const char *names[4] = {"ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"};
    static const int arrows[3][4] = {
        {SL_KEY_LEFT, SL_KEY_RIGHT, SL_KEY_UP, SL_KEY_DOWN},
        {SL_KEY_SHIFT_LEFT, SL_KEY_SHIFT_RIGHT, SL_KEY_SHIFT_UP, SL_KEY_SHIFT_DOWN},
        {SL_KEY_CTRL_LEFT, SL_KEY_CTRL_RIGHT, SL_KEY_CTRL_UP, SL_KEY_CTRL_DOWN},
    };
    for (int i = 0; i < 4; i++)
        if (strcmp(key, names[i]) == 0)
            return arrows[shift ? 1 : ctrl ? 2 : 0][i];
    return -1;
}

/* The lab's code for a browser key (KeyboardEvent.key), or -1 for a key
 * the lab has not (which the browser then keeps: Ctrl+R, F5...). */
static int key_code(const EmscriptenKeyboardEvent *e)
{
    const char *k = e->key;
    int code = arrow_code(k, e->shiftKey, e->ctrlKey);
    if (code >= 0)
        return code;
    if (e->ctrlKey || e->altKey || e->metaKey)
        return -1;
    if (strcmp(k, "PageDown") == 0)
        return SL_KEY_PAGE_DOWN;
    if (strcmp(k, "PageUp") == 0)
        return SL_KEY_PAGE_UP;
    if (strcmp(k, "Tab") == 0)
        return e->shiftKey ? SL_KEY_SHIFT_TAB : SL_KEY_TAB;
    if (strcmp(k, "Escape") == 0)
        return SL_KEY_ESC;
    if (strcmp(k, "Enter") == 0)
        return '\r';
    /* A printable key is one ASCII character (the lab's keys all are). */
    if (k[0] > ' ' - 1 && k[0] < 127 && k[1] == '\0')
        return k[0];
    return -1;
}

static EM_BOOL on_key(int type, const EmscriptenKeyboardEvent *e, void *p)
{
    (void)type;
    shell *s = p;
    int code = key_code(e);
    if (code < 0)
        return EM_FALSE;
    s->hooks.key(s->hooks.app, code);
    return EM_TRUE; /* taken: Tab stays, arrows do not scroll */
}

static void send_keys(shell *s, const int *keys, int n)
{
    for (int i = 0; i < n; i++)
        s->hooks.key(s->hooks.app, keys[i]);
}

static EM_BOOL on_mouse(int type, const EmscriptenMouseEvent *e, void *p)
{
    shell *s = p;
    const int x = (int)e->targetX, y = (int)e->targetY, gy = s->h - 1 - y;
    if (type == EMSCRIPTEN_EVENT_MOUSEUP) {
        if (s->app_drag && s->hooks.release)
            s->hooks.release(s->hooks.app);
        s->app_drag = false;
        sl_mouse_release(&s->mouse);
        return EM_TRUE;
    }
    if (type == EMSCRIPTEN_EVENT_MOUSEMOVE) {
        if (!e->buttons)
            return EM_FALSE;
        if (s->app_drag) {
            if (s->hooks.drag)
                s->hooks.drag(s->hooks.app, x, gy);
            return EM_TRUE;
        }
        int keys[SL_MOUSE_MAX_KEYS];
        send_keys(s, keys, sl_mouse_move(&s->mouse, x, y, keys, SL_MOUSE_MAX_KEYS));
        return EM_TRUE;
    }
    /* A press: left turns (Shift: finely) unless the app takes it, right
     * moves light 0, middle orbits, as glut_shell.c. */
    sl_drag drag = SL_DRAG_NONE;
    switch (e->button) {
    case 0:
        if (s->hooks.press && s->hooks.press(s->hooks.app, x, gy, e->shiftKey)) {
            s->app_drag = true;
            return EM_TRUE;
        }
        drag = e->shiftKey ? SL_DRAG_TURN_FINE : SL_DRAG_TURN;
        break;
    case 1: drag = SL_DRAG_ORBIT; break;
    case 2: drag = SL_DRAG_LIGHT; break;
    default: return EM_FALSE;
    }
    sl_mouse_press(&s->mouse, drag, x, y);
    return EM_TRUE;
}

/* One key per wheel notch, as freeglut's buttons 3 and 4; a touchpad's
 * small deltas add up to notches of 100 (Chromium's line). */
static EM_BOOL on_wheel(int type, const EmscriptenWheelEvent *e, void *p)
{
    (void)type;
    shell *s = p;
    s->wheel += e->deltaY;
    while (s->wheel <= -100.0 || s->wheel >= 100.0) {
        int dir = s->wheel < 0 ? 1 : -1; /* negative deltaY: away from the user */
        s->hooks.key(s->hooks.app, sl_mouse_wheel_key(dir));
        s->wheel += dir * 100.0;
    }
    if (e->deltaMode != DOM_DELTA_PIXEL && s->wheel != 0.0) {
        s->hooks.key(s->hooks.app, sl_mouse_wheel_key(s->wheel < 0 ? 1 : -1));
        s->wheel = 0.0;
    }
    return EM_TRUE;
}

/* The canvas is the window's size in CSS pixels: the lab's text and
 * picture at the scale they have natively. */
static void fit_window(shell *s)
{
    double w = 0, h = 0;
    emscripten_get_element_css_size("#canvas", &w, &h);
    s->w = w > 1 ? (int)w : 1;
    s->h = h > 1 ? (int)h : 1;
    emscripten_set_canvas_element_size("#canvas", s->w, s->h);
    s->hooks.resize(s->hooks.app, s->w, s->h);
    s->dirty = true;
}

static EM_BOOL on_resize(int type, const EmscriptenUiEvent *e, void *p)
{
    (void)type;
    (void)e;
    fit_window(p);
    return EM_FALSE;
}

static void frame(void *p)
{
    shell *s = p;
    if (s->due_ms > 0.0 && emscripten_get_now() >= s->due_ms) {
        s->due_ms = 0.0;
        s->dirty = true;
    }
    if (!s->dirty)
        return;
    s->dirty = false;
    s->hooks.draw(s->hooks.app);
}

bool sl_shell_open(const char *argv0, int w, int h, const char *title, const sl_shell_hooks *hk,
                   char *err, size_t errlen)
{
    (void)argv0;
    static shell sh;
    sh.hooks = *hk;
    if (!sl_web_gl_open(w, h, err, errlen))
        return false;
    the_shell = &sh;
    emscripten_set_keydown_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, &sh, EM_FALSE, on_key);
    emscripten_set_mousedown_callback("#canvas", &sh, EM_FALSE, on_mouse);
    emscripten_set_mouseup_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, &sh, EM_FALSE, on_mouse);
    emscripten_set_mousemove_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, &sh, EM_FALSE, on_mouse);
    emscripten_set_wheel_callback("#canvas", &sh, EM_FALSE, on_wheel);
    emscripten_set_resize_callback(EMSCRIPTEN_EVENT_TARGET_WINDOW, &sh, EM_FALSE, on_resize);
    sl_shell_title(title);
    fit_window(&sh);
    return true;
}

/* The browser's animation frames: a frame is drawn when one is due.  The
 * call never returns (Emscripten unwinds main's stack): the page lives on. */
void sl_shell_run(void)
{
    emscripten_set_main_loop_arg(frame, the_shell, 0, 1);
}

void sl_shell_quit(void)
{
    emscripten_cancel_main_loop();
    /* The page says so (index.html's slLabQuit). */
    emscripten_run_script("if (window.slLabQuit) window.slLabQuit();");
}

void sl_shell_redraw(void)
{
    if (the_shell)
        the_shell->dirty = true;
}

void sl_shell_redraw_after(double ms)
{
    if (!the_shell)
        return;
    double at = emscripten_get_now() + ms;
    if (the_shell->due_ms == 0.0 || at < the_shell->due_ms)
        the_shell->due_ms = at;
}

void sl_shell_title(const char *title)
{
    emscripten_set_window_title(title);
}

/* The browser shows the canvas when the frame's callback returns. */
void sl_shell_swap(void)
{
}

void sl_shell_describe(char *buf, size_t len)
{
    GLint depth_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    snprintf(buf, len, "renderer=%s depth_bits=%d", (const char *)glGetString(GL_RENDERER),
             (int)depth_bits);
}
