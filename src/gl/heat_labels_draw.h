/*
 * heat_labels_draw.h - draws the error bar's labels (core/ui/heat_labels.h)
 * over the error view's image in its viewport (x, y, w, h), window pixels.
 */
#ifndef SHADING_HEAT_LABELS_DRAW_H
#define SHADING_HEAT_LABELS_DRAW_H

#include "core/ui/heat_labels.h"

void sl_heat_labels_draw(const sl_heat_labels *hl, int x, int y, int w, int h);

#endif
