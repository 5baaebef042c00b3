/* plate.c - the material plate's grid, its pick and its key (see
 * plate.h). */
#include "core/lab/plate.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/lab/keys/lab_lights.h"
#include "core/scene/materials.h"
#include "core/ui/textbox.h"

/* Pixels between a sphere and its label, and around a label. */
#define PLATE_GAP 2

static int longest_name(void)
{
    int n = 0;
    for (int i = 0; i < sl_material_count(); i++) {
        int len = (int)strlen(sl_material_at(i)->name);
        n = len > n ? len : n;
    }
    return n;
}

void sl_plate_font(float scale, int *char_w, int *line_h, int *descent)
{
    if (!(scale > 0.0f))
        scale = 1.0f;
    *char_w = (int)ceilf(SL_HUD_CHAR_W * scale);
    *line_h = (int)ceilf(SL_HUD_GLYPH_H * scale);
    *descent = (int)ceilf(SL_HUD_DESCENT * scale);
}

int sl_plate_hud_rows(float scale)
{
    sl_text_metrics m = sl_text_metrics_for(scale);
    return SL_PLATE_HUD_LINES * m.lh + 2 * m.pad;
}

void sl_plate_page_text(int page, int pages, char *buf, size_t len)
{
    snprintf(buf, len, "plate page %d/%d: P %s", page + 1, pages,
             page + 1 < pages ? "next" : "closes");
}

/* A grid of n cells: its columns, rows and sphere size, and whether
 * every label is whole in it. */
typedef struct plate_grid {
    int cols, rows, size;
    bool fits;
} plate_grid;

/* The column count with the largest spheres, whole labels first, but not
 * at any price: at 400x300 whole labels in one grid left spheres 3 pixels
 * across, which show no highlight at all; a sphere two label bands across
 * shows one.  Below that a grid "fits" no more and takes another page. */
static plate_grid best_grid(int w, int h, int n, int label_w, int band)
{
    plate_grid best = {1, n, -1, false};
    for (int c = 1; c <= n; c++) {
        int r = (n + c - 1) / c;
        int cw = w / c, ch = h / r;
        int size = ch - band < cw ? ch - band : cw;
        bool fits = cw >= label_w && size >= 2 * band;
        if ((fits && !best.fits) || (fits == best.fits && size > best.size))
            best = (plate_grid){c, r, size, fits};
    }
    return best;
}

void sl_plate_layout_make(int w, int h, int bottom, int char_w, int line_h, int descent,
                          int page, sl_plate_layout *out)
{
    if (bottom < 0 || bottom >= h)
        bottom = 0;
    memset(out, 0, sizeof *out);
    out->w = w;
    out->h = h;
    out->char_w = char_w = char_w < 1 ? 1 : char_w;
    out->line_h = line_h = line_h < 1 ? 1 : line_h;
    out->descent = descent;
    out->pages = 1;
    int total = sl_material_count();
    if (total > SL_PLATE_MAX)
        total = SL_PLATE_MAX;
    if (w < 1 || h < 1 || total < 1)
        return;
    int label_w = longest_name() * char_w + 2 * PLATE_GAP;
    int band = line_h + 2 * PLATE_GAP;
    /* The fewest pages whose grid fits; none fits: one page, cut labels. */
    int per = total;
    const int gh = h - bottom; /* the grid's rows */
    plate_grid g = best_grid(w, gh, total, label_w, band);
    for (int p = 2; !g.fits && p <= total; p++) {
        int n = (total + p - 1) / p;
        plate_grid t = best_grid(w, gh, n, label_w, band);
        if (t.fits) {
            g = t;
            per = n;
        }
    }
    if (!g.fits) {
        per = total;
        g = best_grid(w, gh, total, label_w, band);
    }
    out->pages = (total + per - 1) / per;
    out->page = page < 0 ? 0 : page >= out->pages ? out->pages - 1 : page;
    int first = out->page * per;
    int count = total - first < per ? total - first : per;
    out->count = count;
    int cols = g.cols, rows = g.rows;
    int cw = w / cols, ch = gh / rows;
    int x0 = (w - cols * cw) / 2, y0 = bottom + (gh - rows * ch) / 2;
    out->cols = cols;
    out->rows = rows;
    for (int i = 0; i < count; i++) {
        sl_plate_cell *c = &out->cells[i];
        c->material = first + i;
        int col = i % cols, row = i / cols;
        c->x = x0 + col * cw;
        c->y = y0 + (rows - 1 - row) * ch; /* the first row at the top */
        c->w = cw;
        c->h = ch;
        /* A cell too small for a line of text has no label: a label
         * never leaves its cell. */
        bool labelled = ch >= band + 1;
        int below = labelled ? band : 0;
        int room = ch - below;
        c->ss = room < cw ? room : cw;
        c->sx = c->x + (cw - c->ss) / 2;
        c->sy = c->y + below + (room - c->ss) / 2;
        int fit = labelled ? (cw - 2 * PLATE_GAP) / char_w : 0;
        if (fit < 0)
            fit = 0;
        if (fit > SL_PLATE_LABEL_MAX - 1)
            fit = SL_PLATE_LABEL_MAX - 1;
        snprintf(c->label, sizeof c->label, "%.*s", fit, sl_material_at(c->material)->name);
        int lw = (int)strlen(c->label) * char_w;
        c->lx = c->x + (cw - lw) / 2;
        c->ly = c->y + PLATE_GAP + descent;
    }
}

bool sl_plate_pick(const sl_plate_layout *l, int x, int y, int *material)
{
    for (int i = 0; i < l->count; i++) {
        const sl_plate_cell *c = &l->cells[i];
        if (x >= c->x && x < c->x + c->w && y >= c->y && y < c->y + c->h) {
            *material = c->material;
            return true;
        }
    }
    return false;
}

int sl_plate_choose_keys(const sl_lab *lab, int material)
{
    if (!sl_material_at(material))
        return 0;
    sl_lab probe = *lab;
    for (int n = 0; n <= sl_material_count(); n++) {
        if (n > 0 && probe.s.material == material)
            return n;
        (void)sl_key_material(&probe, 't');
    }
    return 0;
}

sl_action sl_plate_choose(sl_lab *lab, int material)
{
    sl_action a = {SL_ACT_REDRAW, "no such material"};
    int n = sl_plate_choose_keys(lab, material);
    for (int i = 0; i < n; i++)
        a = sl_key_material(lab, 't');
    return a;
}

bool sl_plate_borrows_light(const sl_lab *lab)
{
    return lab->s.scene.object != SL_OBJECT_FAN && !sl_lights_have_specular(&lab->s.scene);
}

sl_frame sl_plate_frame(const sl_lab *lab, int material, sl_scene *scene)
{
    *scene = lab->s.scene;
    if (sl_plate_borrows_light(lab)) {
        sl_scene lit;
        sl_scene_preset("highlight", &lit);
        memcpy(scene->lights, lit.lights, sizeof scene->lights);
        memcpy(scene->model_ambient, lit.model_ambient, sizeof scene->model_ambient);
        scene->local_viewer = lit.local_viewer;
        scene->lighting = true;
    }
    const sl_material_preset *m = sl_material_at(material);
    if (m)
        scene->material = m->material;
    /* The lab's geometry (the compared mode's for the per-pixel views,
     * which the plate does not compute 30 times), smooth: a mode that
     * draws the unsubdivided solid draws subdivide instead. */
    sl_lab probe = *lab;
    sl_mode mode = sl_mode_is_geometry(lab->s.mode) ? lab->s.mode : sl_frame_compared(lab);
    const sl_mode_info *info = sl_mode_at(mode);
    if (!info || !info->subdivided) {
        mode = SL_MODE_SUBDIVIDE;
        if (probe.s.depth < SL_PLATE_MIN_DEPTH)
            probe.s.depth = SL_PLATE_MIN_DEPTH;
    }
    sl_frame f = sl_frame_for(&probe, mode);
    f.scene = scene;
    f.view = SL_VIEW_GEOMETRY;
    f.gizmo = false;
    return f;
}

sl_action sl_key_plate(sl_lab *lab, int key)
{
    (void)key;
    lab->ov.plate = !lab->ov.plate;
    const char *m = !lab->ov.plate ? NULL
                    : sl_plate_borrows_light(lab)
                        ? "the material plate under the highlight scene's light (this one has no "
                          "specular): a click picks a material, P returns"
                        : "the material plate: a click picks a material, P returns";
    sl_action a = {SL_ACT_REDRAW, m};
    return a;
}
