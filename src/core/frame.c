/* frame.c - what one viewport shows (see frame.h). */
#include "shading/frame.h"

#include <string.h>

sl_frame sl_frame_for(const sl_lab *lab, sl_mode mode)
{
    const sl_state *s = &lab->s;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s->scene;
    f.rot_x = s->rot_x;
    f.rot_y = s->rot_y;
    f.line = s->line;
    f.path = s->path;
    f.gizmo = lab->ov.gizmo;
    const sl_mode_info *info = sl_mode_at(mode);
    f.view = info ? info->view : SL_VIEW_GEOMETRY;
    /* A per-pixel view draws (the error view) or stands beside (the
     * reference) the compared mode's geometry. */
    const sl_mode_info *g = f.view == SL_VIEW_GEOMETRY ? info : sl_mode_at(sl_frame_compared(lab));
    f.faceted = g && g->faceted;
    f.depth = g && g->subdivided ? s->depth : 0;
    return f;
}

sl_mode sl_frame_compared(const sl_lab *lab)
{
    return sl_mode_is_geometry(lab->s.compared) ? lab->s.compared : SL_MODE_SUBDIVIDE;
}

void sl_view_ortho(int w, int h, double out[6])
{
    if (h < 1)
        h = 1;
    if (w < 1)
        w = 1;
    double a = (double)w / (double)h;
    double sx = 1.5, sy = 1.5;
    if (w >= h)
        sx = 1.5 * a;
    else
        sy = 1.5 / a;
    out[0] = -sx;
    out[1] = sx;
    out[2] = -sy;
    out[3] = sy;
    out[4] = -10.0;
    out[5] = 10.0;
}

