/*
 * lab_window.h - shading-lab's window: its state and the pieces
 * main_lab.c's Init / Update / Draw / De-init are made of: the layout of
 * the overlays (hud.h), the picture in its cell, the trace, the
 * screenshot, and the mouse on the code panel and the material plate.
 * GLUT itself is glut_shell.h's.
 */
#ifndef SHADING_LAB_WINDOW_H
#define SHADING_LAB_WINDOW_H

#include <stdbool.h>

#include "core/lab/exercise.h"
#include "core/ui/layout.h"
#include "core/lab/keys/lab_view.h"
#include "core/lab/panel.h"
#include "core/lab/plate.h"
#include "gl/render.h"

typedef struct sl_window {
    sl_lab lab;
    sl_renderer *renderer;
    int width, height;           /* the window, from the reshape callback */
    bool trace;
    unsigned long frames, keys;
    int bench_left, bench_total; /* --bench-frames still to draw; 0 off */
    double bench_t0;
    int status;                  /* what main returns */
    sl_depth_follow follow;      /* --depth auto, following size and scene */
    sl_note note, build;         /* the last key's message; the mesh it built */
    bool built_now;              /* this frame built a mesh: draw one more */
    sl_layout layout;            /* this frame's overlays, for the mouse too */
    sl_panel_layout panel;       /* where the code panel's numbers are */
    sl_plate_layout plate;       /* where the plate's spheres are */
    sl_panel_sel drag_field;     /* a number dragged in the panel, kind 0 none */
    double drag_start;
    double orbit_ms;       /* O: when light 0 was last turned, 0 while it rests */
    int drag_y0;
    bool drag_fine;
    sl_exercise_match match;     /* this frame's exercise figures (exercise_drawn) */
    bool exercise_drawn;
    int help_page;               /* the help's page shown (h, PgDn, PgUp) */
    int plate_page;              /* the plate's page shown (P), from 0 */
} sl_window;

/* The overlays of this window into a->layout; fig NULL when only the
 * picture's cell is wanted.  code: the code panel's text, or NULL. */
void sl_window_layout(sl_window *a, const sl_hud_figures *fig, const char *code);
/* The picture alone (the plate, the compare grid or one frame) into the
 * w x h rectangle at the window's origin; a mesh built on the way is
 * noted in a->build.  False (and the loop told to stop) on a failure. */
bool sl_window_picture(sl_window *a, int w, int h);
/* --trace's line for the frame just drawn, with its HUD's lines. */
void sl_window_trace(sl_window *a, double picture_ms);
/* --bench-frames: counts a frame, prints the figures after the last. */
void sl_window_bench(sl_window *a);
/* The help's paging keys while it is open (help_layout.h): h and PgDn
 * show the next page, PgUp the one before; true when the key was taken
 * (h on the last page is left to the lab, which closes the help). */
bool sl_window_help_key(sl_window *a, int key);
/* P with the plate open on a page that is not its last: the next page,
 * its message written into msg; NULL when P is the lab's (it opens or
 * closes the plate).  A plate that opens on pages says how to turn them
 * (sl_window_plate_opened). */
const char *sl_window_plate_key(sl_window *a, int key, char *msg, size_t len);
/* After the lab's P: page 1, and the message of a plate of several pages
 * at the window's size in msg (NULL when it takes one). */
const char *sl_window_plate_opened(sl_window *a, char *msg, size_t len);
/* While a plate in pages shows: its page as the last frame drew it
 * ("plate page 2/3: P next") in buf, for the HUD; NULL otherwise. */
const char *sl_window_plate_hint(const sl_window *a, char *buf, size_t len);
/* Updates the title after a key or a resize. */
void sl_window_title(sl_window *a);
/* s: the picture at the window's size and the state, as lab-NNNN.png and
 * .ini (shot.h); the absolute path on stdout and in the HUD. */
void sl_window_save(sl_window *a);
/* A left press at window pixel (x, y), origin bottom-left: on the plate it
 * picks a material as t presses (sent through key), on the code panel it
 * grabs a number; false elsewhere. */
bool sl_window_press(sl_window *a, int x, int y, bool shift, void (*key)(void *, int));
void sl_window_drag(sl_window *a, int y);
void sl_window_release(sl_window *a);

#endif
