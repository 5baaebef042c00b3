/* lab_frame.c - a frame of any view, and the picture of a lab state (see lab_frame.h). */
#include "gl/lab_frame.h"

#include <GL/gl.h>

#include "gl/compare.h"
#include "gl/gizmo.h"
#include "gl/heat_labels_draw.h"
#include "core/ui/hud.h"
#include "gl/pixel_views.h"
#include "core/light/reference.h"
#include "core/scene/camera.h"

bool sl_render_view(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
                    size_t errlen)
{
    bool geometry = f->view == SL_VIEW_GEOMETRY;
    /* Decided before anything is drawn: a scene without a reference shows
     * its geometry in every view, and the gizmo with it, where GL has the
     * lights (camera.h). */
    bool gizmo = f->gizmo && (geometry || !sl_reference_supports(f->scene));
    sl_gizmo_lights lights;
    for (int i = 0; gizmo && i < SL_MAX_LIGHTS; i++)
        sl_light_as_drawn(&f->camera, f->rot_x, f->rot_y, &f->scene->lights[i],
                          &lights.drawn[i]);
    /* The adaptive mesh's tolerance is picked by drawing into this
     * viewport, so before the frame is drawn there; the reference view
     * draws no mesh. */
    if (f->view != SL_VIEW_REFERENCE && !sl_render_adaptive_prepare(r, f, x, y, w, h, err, errlen))
        return false;
    bool ok = geometry ? sl_render(r, f, x, y, w, h, err, errlen)
                       : sl_pixel_view_draw(r, f, x, y, w, h, err, errlen);
    if (ok && gizmo)
        sl_gizmo_draw(&lights, sl_text_scale_auto(w, h));
    if (ok && f->view == SL_VIEW_ERROR) {
        /* The bar's numbers and word, at the viewport's own text scale. */
        sl_heat_labels hl;
        sl_heat_labels_make(x, y, w, h, sl_text_scale_auto(w, h), &hl);
        sl_heat_labels_draw(&hl, x, y, w, h);
    }
    return ok;
}

bool sl_render_compare(sl_renderer *r, const sl_lab *lab, int x, int y, int w, int h, bool labels,
                       char *err, size_t errlen)
{
    if (w < 1 || h < 1)
        return true;
    /* Every cell's frame and rectangle first (core's), then the drawing. */
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    int n = sl_compare_cells(lab, cells, SL_COMPARE_MAX_CELLS);
    sl_frame frames[SL_COMPARE_MAX_CELLS];
    sl_rect rects[SL_COMPARE_MAX_CELLS];
    for (int i = 0; i < n; i++) {
        rects[i] = sl_compare_cell(w, h, n, i);
        frames[i] = sl_frame_for(&cells[i].lab, cells[i].mode);
    }
    float scale = labels ? sl_text_scale(&lab->ov, w, h) : 0.0f;
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    glViewport(x, y, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    for (int i = 0; i < n; i++) {
        sl_rect c = rects[i];
        if (c.w < 1 || c.h < 1)
            continue;
        if (!sl_render_view(r, &frames[i], x + c.x, y + c.y, c.w, c.h, err, errlen))
            return false;
    }
    if (labels)
        sl_compare_draw_labels(cells, n, w, h, scale);
    return true;
}

bool sl_render_lab(sl_renderer *r, const sl_lab *lab, int w, int h, char *err, size_t errlen)
{
    if (!lab->ov.compare) {
        sl_frame f = sl_frame_for(lab, lab->s.mode);
        return sl_render_view(r, &f, 0, 0, w, h, err, errlen);
    }
    return sl_render_compare(r, lab, 0, 0, w, h, true, err, errlen);
}
