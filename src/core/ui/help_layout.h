/*
 * help_layout.h - the help (h) laid out beside the picture (no GL): every
 * line of sl_lab_help (lab.h) in columns of keys and words, taking a side
 * of the window of its own so that it covers neither the sphere nor the
 * HUD, and never cutting a word.
 *
 * Of the arrangements that show every row, the narrowest on the right or
 * the lowest at the top, whichever leaves the picture the larger cell;
 * when neither leaves min_pic pixels, the help takes the whole window
 * (until h closes it) and shows the rows that fit whole, with a last line
 * that says how to see the rest ("more keys: a larger window shows them",
 * "resize, or --text-scale 1").
 */
#ifndef SHADING_HELP_LAYOUT_H
#define SHADING_HELP_LAYOUT_H

#include <stdbool.h>

#include "core/ui/textbox.h"

/* Lays the help out in L (L->w x L->h, m's cells): sets L->side,
 * L->picture and L->help_hidden, adds the box and the lines.  True when
 * every row shows. */
bool sl_help_lay_out(sl_layout *L, const sl_text_metrics *m, int min_pic);

#endif
