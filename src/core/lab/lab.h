/*
 * lab.h - the lab's key handler and its key table: no GL, no GLUT.
 *
 * The key handler is a pure function: state (state.h) + key -> state,
 * plus what the front end should do (redraw, save, quit).  Keys are rows
 * of one table (key, name, help text, handler) and view modes rows of
 * mode.h's; the help overlay, --help and the README's key table are
 * generated from or checked against them.  The GLUT callbacks only
 * translate GLUT's arguments into a key and carry out the returned action;
 * shading-render applies the same handler to --keys, so a window after any
 * key sequence equals the headless image.
 */
#ifndef SHADING_LAB_H
#define SHADING_LAB_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/state.h"

/* Applies one key; unknown keys change nothing and return SL_ACT_NONE. */
sl_action sl_lab_key(sl_lab *lab, int key);

/* One row of the key table: a key, as a person types it, what it does
 * and the function that does it.  Keys that do the same thing share the
 * text of `what` (the help folds such rows into one line).  The mode keys
 * are mode.h's rows, not these. */
typedef struct sl_key_info {
    int key;          /* the code sl_lab_key takes */
    const char *name; /* as a person types it: "+", "Left", "Esc" */
    const char *what; /* what it does, a few words */
    sl_action (*run)(sl_lab *lab, int key);
} sl_key_info;

/* The key table and its length. */
const sl_key_info *sl_lab_keys(size_t *count);
/* A key as a file's refusal names it: the table's name and text,
 * "x (light specular up)", or "code N" for a key the table has not. */
const char *sl_lab_key_words(int key, char *buf, size_t size);

/* One line of the help: the keys (folded: "+ =") and what they do. */
typedef struct sl_help_row {
    char keys[48];
    const char *what;
} sl_help_row;
/* The help's lines, the mode keys first, then the key table's rows with
 * equal `what` folded; returns how many were written (at most max). */
size_t sl_lab_help(sl_help_row *rows, size_t max);

#endif
