/* compare_cells.c - the compare view's sets of cells (see compare_cells.h). */
#include "core/state/compare_cells.h"

#include <stdio.h>
#include <string.h>

#include "core/state/frame.h"
#include "core/light/reference.h"

int sl_compare_modes(sl_mode *out, int max)
{
    int n = 0;
    for (int m = 0; m < SL_MODE_COUNT && n < max; m++)
        if (!sl_mode_at((sl_mode)m)->not_compared)
            out[n++] = (sl_mode)m;
    return n;
}

void sl_compare_label(const sl_lab *lab, sl_mode mode, char *buf, size_t len)
{
    if (!sl_mode_is_geometry(mode) && !sl_reference_supports(&lab->s.scene)) {
        /* The cell shows the scene as it is (the fan, a flattened sphere):
         * say so instead of naming a heat map that is not there. */
        snprintf(buf, len, "%s: no reference", sl_mode_name(mode));
    } else if (mode == SL_MODE_ERROR) {
        /* Say which mode the heat map measures (sl_frame_for's choice),
         * and in line mode that it measures the filled geometry: "(fill)",
         * not the HUD's "(filled)", so that "error of subdivide d3 (fill)"
         * fits the 240-pixel cells of a 1200x420 sheet (30 characters
         * and the label's 6-pixel inset pass the cell's edge). */
        char of[48];
        sl_compare_label(lab, sl_frame_compared(lab), of, sizeof of);
        snprintf(buf, len, "error of %s%s", of, lab->s.line ? " (fill)" : "");
    } else if (mode == SL_MODE_REFERENCE && lab->s.line) {
        snprintf(buf, len, "%s (fill)", sl_mode_name(mode));
    } else if (sl_mode_is_geometry(mode) && sl_mode_at(mode)->subdivided)
        /* subdivide and faceted draw the state's depth: say which. */
        snprintf(buf, len, "%s d%d", sl_mode_name(mode), lab->s.depth);
    else
        snprintf(buf, len, "%s", sl_mode_name(mode));
}

/* A cell of the lab's own state in its mode, compare off. */
static sl_compare_item cell_of(const sl_lab *lab, sl_mode mode)
{
    sl_compare_item c;
    memset(&c, 0, sizeof c);
    c.lab = *lab;
    c.lab.ov.compare = false;
    c.lab.s.mode = mode;
    c.mode = mode;
    return c;
}

static int modes_cells(const sl_lab *lab, sl_compare_item *out, int max)
{
    sl_mode modes[SL_MODE_COUNT];
    int n = sl_compare_modes(modes, SL_MODE_COUNT);
    int k = 0;
    for (int i = 0; i < n && k < max; i++) {
        out[k] = cell_of(lab, modes[i]);
        sl_compare_label(lab, modes[i], out[k].label, sizeof out[k].label);
        k++;
    }
    return k;
}

/* Slide 7: v, the direction to the viewer, is (0,0,1) for a viewer at
 * infinity and the true direction to the eye with a local viewer. */
static int viewer_cells(const sl_lab *lab, sl_compare_item *out, int max)
{
    int k = 0;
    for (int local = 0; local < 2 && k < max; local++) {
        out[k] = cell_of(lab, lab->s.mode);
        out[k].lab.s.scene.local_viewer = local != 0;
        char mode[48];
        sl_compare_label(&out[k].lab, lab->s.mode, mode, sizeof mode);
        snprintf(out[k].label, sizeof out[k].label, "%s, %s", mode,
                 local ? "local viewer" : "viewer at infinity");
        k++;
    }
    return k;
}

/* Slides 43-45: the normal matrix is the inverse transpose, so a scale
 * changes the normals' lengths (and, non-uniform, their directions). */
static int normalize_cells(const sl_lab *lab, sl_compare_item *out, int max)
{
    static const struct {
        float scale[3];
        sl_normalize_mode normalize;
        const char *label;
    } cases[] = {
        /* Short labels: seven cells of a 4 x 2 sheet leave 22 characters. */
        {{1.0f, 1.0f, 1.0f}, SL_NORMALIZE_OFF, "no scale"},
        {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_OFF, ".5, off: wrong"},
        {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_RESCALE, ".5, RESCALE: right"},
        {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_ON, ".5, NORMALIZE: right"},
        {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_OFF, "y .5, off: wrong"},
        {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_RESCALE, "y .5, RESCALE: wrong"},
        {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_ON, "y .5, NORMALIZE: right"},
    };
    int k = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0] && k < max; i++) {
        out[k] = cell_of(lab, lab->s.mode);
        sl_scene *s = &out[k].lab.s.scene;
        memcpy(s->scale, cases[i].scale, sizeof s->scale);
        s->normalize = cases[i].normalize;
        snprintf(out[k].label, sizeof out[k].label, "%s", cases[i].label);
        k++;
    }
    return k;
}

/* Slide 49: flat, Gouraud and Phong shading of one sphere, the mesh at the
 * lab's depth for the first two (the faceted mode and subdivide), the
 * exact sphere for Phong (the reference). */
static int shading_cells(const sl_lab *lab, sl_compare_item *out, int max)
{
    static const struct {
        sl_mode mode;
        const char *what;
    } cases[] = {
        {SL_MODE_FACETED, "flat"},
        {SL_MODE_SUBDIVIDE, "Gouraud"},
        {SL_MODE_REFERENCE, "Phong"},
    };
    int k = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0] && k < max; i++) {
        out[k] = cell_of(lab, cases[i].mode);
        char mode[48];
        sl_compare_label(lab, cases[i].mode, mode, sizeof mode);
        snprintf(out[k].label, sizeof out[k].label, "%s: %s", cases[i].what, mode);
        k++;
    }
    return k;
}

static const struct {
    const char *name;
    int (*cells)(const sl_lab *lab, sl_compare_item *out, int max);
} sets[SL_COMPARE_SET_COUNT] = {
    [SL_COMPARE_MODES] = {"modes", modes_cells},
    [SL_COMPARE_VIEWER] = {"viewer", viewer_cells},
    [SL_COMPARE_NORMALIZE] = {"normalize", normalize_cells},
    [SL_COMPARE_SHADING] = {"shading", shading_cells},
};

const char *sl_compare_set_name(sl_compare_set s)
{
    return s >= 0 && s < SL_COMPARE_SET_COUNT ? sets[s].name : "?";
}

bool sl_compare_set_parse(const char *name, sl_compare_set *out)
{
    for (int i = 0; i < SL_COMPARE_SET_COUNT; i++)
        if (strcmp(name, sets[i].name) == 0) {
            *out = (sl_compare_set)i;
            return true;
        }
    return false;
}

const char *sl_compare_set_list(void)
{
    return "modes, viewer, normalize, shading";
}

int sl_compare_cells(const sl_lab *lab, sl_compare_item *out, int max)
{
    sl_compare_set s = lab->ov.compare_set;
    if (s < 0 || s >= SL_COMPARE_SET_COUNT)
        s = SL_COMPARE_MODES;
    return sets[s].cells(lab, out, max);
}

int sl_compare_cell_count(const sl_lab *lab)
{
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    return sl_compare_cells(lab, cells, SL_COMPARE_MAX_CELLS);
}

sl_mode sl_compare_cell_mode(const sl_lab *lab, int i)
{
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    int n = sl_compare_cells(lab, cells, SL_COMPARE_MAX_CELLS);
    return i >= 0 && i < n ? cells[i].mode : lab->s.mode;
}

void sl_compare_cell_label(const sl_lab *lab, int i, char *buf, size_t len)
{
    sl_compare_item cells[SL_COMPARE_MAX_CELLS];
    int n = sl_compare_cells(lab, cells, SL_COMPARE_MAX_CELLS);
    snprintf(buf, len, "%s", i >= 0 && i < n ? cells[i].label : "");
}
