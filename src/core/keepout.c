/* keepout.c - what the overlays leave alone in a cell (see keepout.h). */
#include "shading/keepout.h"

#include <math.h>

static double scene_extent(const sl_scene *s)
{
    double e = 1.0;
    for (int i = 0; i < 3; i++)
        if (fabs(s->scale[i]) > e)
            e = fabs(s->scale[i]);
    return e;
}

void sl_layout_disc(sl_box cell, int *cx, int *cy, int *r)
{
    int m = cell.w < cell.h ? cell.w : cell.h;
    *cx = cell.x + cell.w / 2;
    *cy = cell.y + cell.h / 2;
    /* The unit sphere in a view of +-1.5 on the smaller side. */
    *r = (int)ceil(m / 3.0);
}

void sl_keep_disc(sl_box cell, const sl_scene *s, int *cx, int *cy, int *r)
{
    sl_layout_disc(cell, cx, cy, r);
    *r = (int)ceil(*r * scene_extent(s) * 1.03) + SL_HUD_DISC_MARGIN;
}

/* Where gizmo.c draws a light, in view units (the ortho view's +-1.5 on
 * the smaller side): a positional light's cross (0.1 each way), a
 * directional light's arrow from 1.15 to 1.7 along its direction with its
 * head and end cross (0.12 wide). */
static bool marker_units(const sl_light *l, double lo[2], double hi[2], double at[2])
{
    if (!l->enabled)
        return false;
    const float *p = l->position;
    if (p[3] == 0.0f) {
        double n = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
        if (!(n > 0.0))
            return false;
        for (int k = 0; k < 2; k++) {
            double a = 1.15 * p[k] / n, b = 1.7 * p[k] / n;
            lo[k] = (a < b ? a : b) - 0.12;
            hi[k] = (a < b ? b : a) + 0.12;
            at[k] = b;
        }
        return true;
    }
    for (int k = 0; k < 2; k++) {
        at[k] = p[k] / p[3];
        lo[k] = at[k] - 0.1;
        hi[k] = at[k] + 0.1;
    }
    return isfinite(at[0]) && isfinite(at[1]);
}

static int clampi(double v)
{
    return v < -1e6 ? -1000000 : v > 1e6 ? 1000000 : (int)floor(v);
}

bool sl_layout_marker(const sl_scene *s, int i, sl_box cell, sl_box *out)
{
    double lo[2], hi[2], at[2];
    if (i < 0 || i >= SL_MAX_LIGHTS || !marker_units(&s->lights[i], lo, hi, at))
        return false;
    int cx, cy, r;
    sl_layout_disc(cell, &cx, &cy, &r);
    double ppu = (cell.w < cell.h ? cell.w : cell.h) / 3.0; /* pixels per view unit */
    int x0 = clampi(cx + lo[0] * ppu) - 2, x1 = clampi(cx + hi[0] * ppu) + 3;
    int y0 = clampi(cy + lo[1] * ppu) - 2, y1 = clampi(cy + hi[1] * ppu) + 3;
    *out = sl_box_make(x0, y0, x1 - x0, y1 - y0);
    return true;
}

bool sl_light_outside(const sl_light *l, sl_box cell)
{
    double lo[2], hi[2], at[2];
    if (!marker_units(l, lo, hi, at) || l->position[3] == 0.0f)
        return false;
    int m = cell.w < cell.h ? cell.w : cell.h;
    double ax = 1.5 * cell.w / (m > 0 ? m : 1), ay = 1.5 * cell.h / (m > 0 ? m : 1);
    return fabs(at[0]) > ax || fabs(at[1]) > ay;
}

