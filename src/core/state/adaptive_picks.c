/* adaptive_picks.c - the tolerances picked for adaptive frames (see
 * adaptive_picks.h). */
#include "core/state/adaptive_picks.h"

#include <string.h>

static void key_of(const sl_frame *f, int w, int h, sl_adaptive_pick_key *k)
{
    memset(k, 0, sizeof *k);
    memcpy(&k->scene, f->scene, sizeof k->scene);
    k->camera = f->camera;
    k->rot_x = f->rot_x;
    k->rot_y = f->rot_y;
    k->w = w;
    k->h = h;
}

bool sl_adaptive_picks_find(const sl_adaptive_picks *p, const sl_frame *f, int w, int h,
                            double *tolerance, double *interior_rmse)
{
    sl_adaptive_pick_key k;
    key_of(f, w, h, &k);
    for (int i = 0; i < p->n; i++)
        if (memcmp(&p->e[i].key, &k, sizeof k) == 0) {
            if (tolerance)
                *tolerance = p->e[i].tolerance;
            if (interior_rmse)
                *interior_rmse = p->e[i].rmse;
            return true;
        }
    return false;
}

void sl_adaptive_picks_keep(sl_adaptive_picks *p, const sl_frame *f, int w, int h,
                            double tolerance, double interior_rmse)
{
    int slot = 0;
    if (p->n < SL_ADAPTIVE_PICKS)
        slot = p->n++;
    else
        for (int i = 1; i < SL_ADAPTIVE_PICKS; i++)
            if (p->e[i].used < p->e[slot].used)
                slot = i;
    key_of(f, w, h, &p->e[slot].key);
    p->e[slot].tolerance = tolerance;
    p->e[slot].rmse = interior_rmse;
    p->e[slot].used = ++p->clock;
}
