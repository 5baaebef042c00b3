/*
 * hud.h - what the window's HUD says (no GL): the mode and depth in words
 * (the title too), the frame's own figures, the last key's message while
 * it lasts, the text scale.  Where the lines go is layout.h's.
 */
#ifndef SHADING_HUD_H
#define SHADING_HUD_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/frame.h"
#include "core/lab/keys/lab_view.h"
#include "core/light/reference.h"
#include "core/state/state.h"
#include "core/ui/textbox.h"

/* A message shows this long, or until the next key. */
#define SL_HUD_NOTE_MS 4000.0

/* The figures of the frame being drawn, for the HUD. */
typedef struct sl_hud_figures {
    double picture_ms;             /* this frame's picture, drawn and finished
                                      before the HUD; < 0 when not measured */
    const char *message;           /* the last key's message while it lasts, or NULL */
    const char *build;             /* "depth 8 mesh built once in 966 ms", or NULL */
    const sl_error_figures *error; /* e: this frame's figures, or NULL */
    const char *depth_reason;      /* --depth auto: the depth and why, or NULL */
    const char *caption;           /* the tour step's caption (tour.h), or NULL */
    const sl_adaptive_info *adaptive; /* the adaptive mesh drawn (render.h), or NULL */
    const char *pages;             /* how to reach the rest of a view in pages (the
                                      plate's "plate page 1/3: P next"), or NULL */
} sl_hud_figures;

/* The text scale for a w x h window when the state leaves it to the
 * window (ov.text_scale 0): 1 below 768 pixels on the smaller side, then
 * that side / 384 in quarter steps up to 4, so that at 1280x960 a capital
 * is 22.5 pixels tall. */
float sl_text_scale_auto(int w, int h);
/* The scale in force: ov->text_scale (1-4) or the window's. */
float sl_text_scale(const sl_overlays *ov, int w, int h);

/* The first HUD line: what is drawn and at which depth, with the state's
 * depth named apart from the depth drawn when they differ ("mode flat
 * icosahedron, not subdivided (depth 5 is subdivide's)"), and the mode an
 * error view measures ("mode error of subdivide d2"). */
void sl_hud_mode_line(const sl_lab *lab, char *buf, size_t len);
/* The window's title, the same words: "shading-lab: error of flat". */
void sl_hud_title(const sl_lab *lab, char *buf, size_t len);

/* A HUD line and how much it matters: when room is short the least
 * important (the largest priority) are left out first, and the rest keep
 * their order. */
typedef struct sl_hud_item {
    sl_text_line line; /* text and ink; placed by the layout */
    int priority;      /* 0: the mode line, always shown when anything is */
} sl_hud_item;
#define SL_HUD_ITEMS_MAX 24

/* The HUD's lines, unwrapped and unplaced, in their order; the last is
 * the hint "h: keys".  Returns how many were written (at most max). */
int sl_hud_items(const sl_lab *lab, const sl_hud_figures *fig, sl_hud_item *out, int max);

/* A message that belongs to the key that caused it: it shows until
 * another key comes or SL_HUD_NOTE_MS pass. */
typedef struct sl_note {
    char text[2 * SL_HUD_TEXT_MAX];
    unsigned long key; /* the key count when it was set */
    double t_ms;       /* when */
    bool set;
} sl_note;
void sl_note_set(sl_note *n, const char *text, unsigned long key, double now_ms);
/* The text while it lasts, else NULL. */
const char *sl_note_text(const sl_note *n, unsigned long key, double now_ms);
/* Milliseconds until it goes (0 when gone): the window redraws then. */
double sl_note_left_ms(const sl_note *n, unsigned long key, double now_ms);

#endif
