/* plate_draw.c - draws the material plate (plate.h): each preset's sphere in
 * its cell through the scene frame (render.h), the lab's lights, mode,
 * depth and rotation, then the labels in the built-in font. */
#include <GL/gl.h>
#include <string.h>

#include "core/scene/materials.h"
#include "core/lab/plate.h"
#include "gl/plate_draw.h"
#include "gl/render.h"
#include "gl/text.h"

/* The cell of the material the scene has, or -1 (a material changed by
 * hand is none of them). */
static int current(const sl_lab *lab)
{
    for (int i = 0; i < sl_material_count(); i++)
        if (memcmp(&sl_material_at(i)->material, &lab->s.scene.material,
                   sizeof lab->s.scene.material) == 0)
            return i;
    return -1;
}

bool sl_plate_draw(sl_renderer *r, const sl_lab *lab, int w, int h, int bottom, float scale,
                   int page, sl_plate_layout *layout, char *err, size_t errlen)
{
    static const float label[3] = {1.0f, 1.0f, 1.0f};
    static const float frame[4] = {1.0f, 0.85f, 0.2f, 1.0f};
    sl_plate_layout l;
    if (!(scale > 0.0f))
        scale = 1.0f;
    int char_w, line_h, descent;
    sl_plate_font(scale, &char_w, &line_h, &descent);
    sl_plate_layout_make(w, h, bottom, char_w, line_h, descent, page, &l);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, w > 0 ? w : 1, h > 0 ? h : 1);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Each cell's sphere, lit so the material reads (plate.h). */
    for (int i = 0; i < l.count; i++) {
        const sl_plate_cell *c = &l.cells[i];
        if (c->ss < 1)
            continue;
        sl_scene s;
        sl_frame f = sl_plate_frame(lab, c->material, &s);
        if (!sl_render(r, &f, c->sx, c->sy, c->ss, c->ss, err, errlen))
            return false;
    }
    sl_text_begin(w, h);
    int at = current(lab) - (l.count > 0 ? l.cells[0].material : 0);
    if (at >= 0 && at < l.count) {
        /* The material the picture has: a frame round its cell, when
         * this page holds it. */
        const sl_plate_cell *c = &l.cells[at];
        sl_text_panel(c->x, c->y, c->w, 1, frame);
        sl_text_panel(c->x, c->y + c->h - 1, c->w, 1, frame);
        sl_text_panel(c->x, c->y, 1, c->h, frame);
        sl_text_panel(c->x + c->w - 1, c->y, 1, c->h, frame);
    }
    /* plate.h places each name in a box of char_w-pixel cells, centred
     * under its sphere; the prose face is narrower, so it is centred in
     * that box by its own width. */
    sl_font face = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * scale);
    for (int i = 0; i < l.count; i++) {
        const char *name = l.cells[i].label;
        int slack = (int)strlen(name) * char_w - sl_font_width(&face, name);
        sl_text_draw_scaled(l.cells[i].lx + (slack > 0 ? slack / 2 : 0), l.cells[i].ly, name,
                            label, scale);
    }
    if (layout)
        *layout = l;
    return true;
}
