/*
 * heat_labels.h - the numbers and the word beside the error view's colour
 * bar (reference.h's sl_heat_map draws the bar, 0 at the bottom to
 * SL_HEAT_SCALE_LEVELS at the top, a tick every 32 levels): where each
 * goes, no GL.  gl/heat_labels_draw.c draws them; the layout keeps their
 * box clear of the HUD.
 */
#ifndef SHADING_HEAT_LABELS_H
#define SHADING_HEAT_LABELS_H

#include "core/ui/textbox.h"

#define SL_HEAT_LABELS_MAX 6
typedef struct sl_heat_label {
    int x, y;  /* baseline-left, window pixels */
    sl_box back; /* its backing */
    char text[24];
} sl_heat_label;

typedef struct sl_heat_labels {
    int n;
    sl_heat_label label[SL_HEAT_LABELS_MAX];
    sl_box box;   /* every label's ink and backing, 0x0 when none */
    float scale;  /* the text scale they are drawn at */
} sl_heat_labels;

/* The labels of the bar of an error view drawn in the viewport (x, y, w,
 * h): "error" over the bar's top, the levels 0 to SL_HEAT_SCALE_LEVELS at
 * their ticks, right-aligned left of the bar, as many as fit without
 * touching one another or the sphere's disc (keepout.h: a small view
 * keeps the ends only); none when the view has no bar (narrower than 4
 * bars). */
void sl_heat_labels_make(int x, int y, int w, int h, float scale, sl_heat_labels *out);

#endif
