/*
 * compare_cells.h - what each cell of the compare view shows (no GL).
 *
 * A compare set is a list of cells, each a whole lab state and a mode with
 * its label, drawn side by side at the lab's rotation, depth, camera and
 * polygon mode:
 *   - modes: every mode of the mode table but those it marks
 *     not_compared (slide 49 as a live demo);
 *   - viewer: the lab's mode with GL_LIGHT_MODEL_LOCAL_VIEWER off and on:
 *     the highlight where a viewer at infinity sees it, and where the eye
 *     6 units away does (slide 7's v, the direction to the viewer);
 *   - normalize: the seven cases of slides 43-45 (no scale; glScalef
 *     uniform and not, each with normals as they come, GL_RESCALE_NORMAL
 *     and GL_NORMALIZE), on the lab's scene;
 *   - shading: slide 49, flat, Gouraud and Phong on the same sphere (the
 *     faceted mode and subdivide at the lab's depth, the reference).
 * A set is a row of sl_compare_set_info; adding one is a row and its cell
 * function.  The front ends draw the cells (lab_frame.h), the layout keeps
 * their labels clear (layout.h), the HUD names the set.
 */
#ifndef SHADING_COMPARE_CELLS_H
#define SHADING_COMPARE_CELLS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/lab/lab.h"

/* sl_compare_set is state.h's (the lab's overlays hold it). */

/* The most cells a set has. */
#define SL_COMPARE_MAX_CELLS 8

typedef struct sl_compare_item {
    sl_lab lab;     /* the state the cell draws (compare off in it) */
    sl_mode mode;   /* the mode it draws in */
    char label[96]; /* e.g. "subdivide d3", "local viewer" */
} sl_compare_item;

/* "modes", "viewer", "normalize"; parse is false for anything else. */
const char *sl_compare_set_name(sl_compare_set s);
bool sl_compare_set_parse(const char *name, sl_compare_set *out);
/* "modes, viewer, normalize, shading" for messages (every set's name). */
const char *sl_compare_set_list(void);

/* The cells of the lab's compare set (lab->ov.compare_set), at most max
 * written; returns how many. */
int sl_compare_cells(const sl_lab *lab, sl_compare_item *out, int max);
/* How many cells the lab's set has. */
int sl_compare_cell_count(const sl_lab *lab);
/* The label of cell i of the lab's set ("" past the last). */
void sl_compare_cell_label(const sl_lab *lab, int i, char *buf, size_t len);
/* The mode cell i draws in (the lab's mode past the last). */
sl_mode sl_compare_cell_mode(const sl_lab *lab, int i);

/* The modes set's modes, in order: every mode of the table but the
 * not_compared ones; returns how many were written (at most max). */
int sl_compare_modes(sl_mode *out, int max);
/* The label of a mode's cell in the modes set, e.g. "subdivide d3". */
void sl_compare_label(const sl_lab *lab, sl_mode mode, char *buf, size_t len);

#endif
