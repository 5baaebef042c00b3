/* lab_frame.c - a frame of any view, and the picture of a lab state (see lab_frame.h). */
#include "shading/lab_frame.h"

#include <GL/gl.h>

#include "shading/compare.h"
#include "shading/gizmo.h"
#include "shading/pixel_views.h"
#include "shading/reference.h"

bool sl_render_view(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
                    size_t errlen)
{
    bool geometry = f->view == SL_VIEW_GEOMETRY;
    bool ok = geometry ? sl_render(r, f, x, y, w, h, err, errlen)
                       : sl_pixel_view_draw(r, f, x, y, w, h, err, errlen);
    /* A scene without a reference shows its geometry in every view, and
     * the gizmo with it. */
    if (ok && f->gizmo && (geometry || !sl_reference_supports(f->scene)))
        sl_gizmo_draw(f);
    return ok;
}

bool sl_render_lab(sl_renderer *r, const sl_lab *lab, int w, int h, char *err, size_t errlen)
{
    if (!lab->ov.compare) {
        sl_frame f = sl_frame_for(lab, lab->s.mode);
        return sl_render_view(r, &f, 0, 0, w, h, err, errlen);
    }
    /* A grid may have an empty cell, which no frame clears. */
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sl_mode modes[SL_MODE_COUNT];
    int n = sl_compare_modes(modes, SL_MODE_COUNT);
    for (int i = 0; i < n; i++) {
        sl_rect c = sl_compare_cell(w, h, n, i);
        if (c.w < 1 || c.h < 1)
            continue;
        sl_frame f = sl_frame_for(lab, modes[i]);
        if (!sl_render_view(r, &f, c.x, c.y, c.w, c.h, err, errlen))
            return false;
    }
    sl_compare_draw_labels(lab, modes, n, w, h);
    return true;
}
