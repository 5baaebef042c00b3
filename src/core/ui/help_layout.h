/*
 * help_layout.h - the help (h) laid out beside the picture (no GL): every
 * line of sl_lab_help (lab.h) in columns of keys and words, taking a side
 * of the window of its own so that it covers neither the sphere nor the
 * HUD, and never cutting a word.
 *
 * Of the arrangements that show every row, the narrowest on the right or
 * the lowest at the top, whichever leaves the picture the larger cell,
 * when the picture keeps two fifths of the window's smaller side.  Else
 * the rows go on pages beside a picture two fifths of the window wide
 * (or high), each page titled "keys, page i/n" with the keys that page
 * on (h or PgDn, PgUp; h after the last closes); a window too small for
 * that has the pages take it whole, and one too small for a row a page
 * shows what fits and says how to see the rest.
 */
#ifndef SHADING_HELP_LAYOUT_H
#define SHADING_HELP_LAYOUT_H

#include <stdbool.h>

#include "core/ui/textbox.h"

/* Lays the help out in L (L->w x L->h, m's cells): sets L->side,
 * L->picture, L->help_pages, L->help_page and L->help_hidden, adds the
 * box and the lines of page `page` (from 0; clamped to the pages there
 * are).  True when every row is on some page. */
bool sl_help_lay_out(sl_layout *L, const sl_text_metrics *m, int min_pic, int page);

#endif
