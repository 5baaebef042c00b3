/*
 * glut_shell.h - the freeglut window the lab runs in: GLUT's callbacks
 * turned into the lab's own events.
 *
 * Keys arrive as lab.h's key codes (arrows, Shift+arrows for the light,
 * Ctrl+arrows for the fine turn, PgUp / PgDn, Tab / Shift+Tab).  The mouse
 * arrives as the same key codes (mouse.h: a drag is arrow keys, the wheel
 * + and -), unless the app takes a press itself (a click on the code
 * panel or the material plate), so that --keys replays whatever the mouse
 * did.  Window pixels are handed on with the origin at the bottom-left,
 * as glViewport's, not GLUT's top-left.
 *
 * Links freeglut and libGL, never OSMesa (docs/design.md: one GL per process).
 */
#ifndef SHADING_GLUT_SHELL_H
#define SHADING_GLUT_SHELL_H

#include <stdbool.h>
#include <stddef.h>

typedef struct sl_shell_hooks {
    void *app;
    void (*draw)(void *app);             /* a frame is due */
    void (*key)(void *app, int key);     /* a key code of lab.h */
    void (*resize)(void *app, int w, int h);
    /* A left press at (x, y): true when the app takes this drag itself
     * (drag and release then go to it), false to turn it into keys. */
    bool (*press)(void *app, int x, int y, bool shift);
    void (*drag)(void *app, int x, int y);
    void (*release)(void *app);
    void (*closing)(void *app);          /* the close button: the context still exists */
    const int *status; /* the exit status, for classic GLUT, whose loop never returns */
} sl_shell_hooks;

/* Opens a w x h window titled title (GLUT sees only argv0, so it cannot
 * take a flag of the lab's for one of its own).  False with a reason when
 * there is no display or no window. */
bool sl_shell_open(const char *argv0, int w, int h, const char *title, const sl_shell_hooks *hooks,
                   char *err, size_t errlen);
/* Runs until sl_shell_quit or the close button. */
void sl_shell_run(void);
void sl_shell_quit(void);
void sl_shell_redraw(void);
/* A redraw ms milliseconds from now (a message's end). */
void sl_shell_redraw_after(double ms);
void sl_shell_title(const char *title);
void sl_shell_swap(void);
/* The window system's figures of the drawable, for --trace. */
void sl_shell_describe(char *buf, size_t len);

#endif
