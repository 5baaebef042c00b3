/* frame.c - what one viewport shows (see frame.h). */
#include "shading/frame.h"

#include <string.h>

sl_frame sl_frame_for(const sl_lab *lab, sl_mode mode, sl_draw_path path)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &lab->scene;
    f.rot_x = lab->rot_x;
    f.rot_y = lab->rot_y;
    f.line = lab->line;
    f.path = path;
    f.gizmo = lab->gizmo;
    if (mode == SL_MODE_REFERENCE || mode == SL_MODE_ERROR) {
        /* The error view draws the compared mode's geometry first. */
        f.view = mode == SL_MODE_REFERENCE ? SL_VIEW_REFERENCE : SL_VIEW_ERROR;
        mode = sl_mode_is_geometry(lab->compared) ? lab->compared : SL_MODE_SUBDIVIDE;
    }
    f.faceted = mode == SL_MODE_FLAT;
    f.depth = mode == SL_MODE_SUBDIVIDE ? lab->depth : 0;
    return f;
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

