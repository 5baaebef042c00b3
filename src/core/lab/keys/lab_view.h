/*
 * lab_view.h - the keys the window adds to the key table (rows of lab.c's
 * key_table): the text scale and the fine turn the mouse's Shift+drag
 * sends; and --depth auto following the window's size and the scene.
 * Pure state changes like every handler (no GL, no GLUT), so --keys
 * replays them headless.
 */
#ifndef SHADING_LAB_VIEW_H
#define SHADING_LAB_VIEW_H

#include <stdbool.h>

#include "core/state/depth_auto.h"
#include "core/state/state.h"

/* Text scales --text-scale and > take; 0 follows the window (hud.h). */
#define SL_TEXT_SCALE_MAX 4
#define SL_TEXT_SCALE_STEPS (SL_TEXT_SCALE_MAX + 1)

/* Degrees a fine turn key (Ctrl+arrows, <c-left> ...) turns the model. */
#define SL_LAB_FINE_STEP 1.0f

/* >: the text scale in turn 1, 2, 3, 4, then back to following the
 * window's size (0). */
sl_action sl_key_text_scale(sl_lab *lab, int key);
/* Ctrl+arrows: turn the model like the arrows, by SL_LAB_FINE_STEP. */
sl_action sl_key_turn_fine(sl_lab *lab, int key);

/* --depth auto, kept while the lab runs: the depth is the auto pick for
 * the current size and scene until + or - takes over; r returns to the
 * start, auto included. */
typedef struct sl_depth_follow {
    bool start_on; /* --depth auto was given */
    bool on;       /* the depth still follows */
    char reason[SL_AUTO_REASON_MAX + 16]; /* "depth 4, " and depth_auto.h's reason */
} sl_depth_follow;

/* After key (or -1 for a new size w x h): picks the depth again when it
 * follows; a depth key (+ = -) stops it, r starts it again.  True when
 * the depth changed. */
bool sl_depth_follow_update(sl_depth_follow *f, sl_lab *lab, int key, int w, int h);

#endif
