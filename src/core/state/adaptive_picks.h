/*
 * adaptive_picks.h - the tolerances picked for adaptive frames, kept by
 * the view they were picked for (plain data, no GL: render.h's renderer
 * owns one; pixel_views.h's sl_render_adaptive_prepare measures them).
 * A pick depends on everything the frame's image and its reference depend
 * on: the scene, the camera, the rotation and the viewport's size; the key
 * holds them by value and is compared byte for byte (zeroed, then
 * filled), so a new dependency of the scene cannot be missed.
 */
#ifndef SHADING_ADAPTIVE_PICKS_H
#define SHADING_ADAPTIVE_PICKS_H

#include <stdbool.h>
#include <stdint.h>

#include "core/state/frame.h"

/* Views kept: the window's frame, the compare view's cells and an
 * exercise's two halves, with room to turn back to a view just left. */
#define SL_ADAPTIVE_PICKS 8

typedef struct sl_adaptive_pick_key {
    sl_scene scene;
    sl_camera camera;
    float rot_x, rot_y;
    int w, h;
} sl_adaptive_pick_key;

typedef struct sl_adaptive_picks {
    struct {
        sl_adaptive_pick_key key;
        double tolerance, rmse;
        uint64_t used;
    } e[SL_ADAPTIVE_PICKS];
    int n;
    uint64_t clock;
} sl_adaptive_picks;

/* The tolerance kept for f's view in a w x h viewport, and the interior
 * RMSE measured with it (either pointer may be NULL); false when none is. */
bool sl_adaptive_picks_find(const sl_adaptive_picks *p, const sl_frame *f, int w, int h,
                            double *tolerance, double *interior_rmse);
/* Keeps one, over the least recently kept when all are taken. */
void sl_adaptive_picks_keep(sl_adaptive_picks *p, const sl_frame *f, int w, int h,
                            double tolerance, double interior_rmse);

#endif
