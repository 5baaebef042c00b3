/* hud.c - what the window's HUD says (see hud.h). */
#include "core/ui/hud.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/state/compare_cells.h"
#include "core/state/frame.h"
#include "core/light/reference.h"
#include "os/printf.h"

/* --- text scale ---------------------------------------------------------- */

float sl_text_scale_auto(int w, int h)
{
    int m = w < h ? w : h;
    /* Below 768 pixels the font's own size reads best (a zoomed bitmap
     * font repeats rows unevenly) and the room is short anyway. */
    if (m < 768)
        return 1.0f;
    float s = floorf((float)m / 384.0f * 4.0f) / 4.0f;
    return s > (float)SL_TEXT_SCALE_MAX ? (float)SL_TEXT_SCALE_MAX : s;
}

float sl_text_scale(const sl_overlays *ov, int w, int h)
{
    if (ov->text_scale >= 1 && ov->text_scale <= SL_TEXT_SCALE_MAX)
        return (float)ov->text_scale;
    return sl_text_scale_auto(w, h);
}

/* --- what the HUD says ---------------------------------------------------- */

/* "subdivide d3" or "flat": the geometry a mode draws. */
static void geometry_label(const sl_lab *lab, sl_mode m, char *buf, size_t len)
{
    const sl_mode_info *i = sl_mode_at(m);
    if (i && i->subdivided)
        snprintf(buf, len, "%s d%d", i->name, lab->s.depth);
    else
        snprintf(buf, len, "%s", sl_mode_name(m));
}

/* What the state shows, in words: the mode or "error of <geometry>",
 * whether the depth is the one drawn, and the geometry's mode. */
typedef struct shown {
    char what[80];
    bool subdivided; /* the geometry drawn is the subdivided sphere */
    bool reference;  /* no geometry: the exact sphere per pixel */
    bool fan;        /* the fan of slides 33-38: no depth at all */
    const char *geometry;
} shown;

/* A per-pixel view in line mode: sl_frame_for draws and measures the
 * filled geometry (against the reference's disc, lines would leave most
 * of the sphere background: rmse 93 at depth 3), so the words say so. */
static bool filled_for_line(const sl_lab *lab, sl_mode m)
{
    const sl_mode_info *i = sl_mode_at(m);
    return lab->s.line && i && i->view != SL_VIEW_GEOMETRY;
}

static shown shown_of(const sl_lab *lab)
{
    shown w;
    memset(&w, 0, sizeof w);
    const sl_mode_info *i = sl_mode_at(lab->s.mode);
    w.reference = i && i->view == SL_VIEW_REFERENCE;
    w.fan = lab->s.scene.object == SL_OBJECT_FAN;
    sl_mode g = i && i->view == SL_VIEW_ERROR ? sl_frame_compared(lab) : lab->s.mode;
    const sl_mode_info *gi = sl_mode_at(g);
    w.subdivided = gi && gi->subdivided && !w.reference && !w.fan;
    w.geometry = sl_mode_name(g);
    const char *filled = filled_for_line(lab, lab->s.mode) ? " (filled)" : "";
    if (i && i->view == SL_VIEW_ERROR) {
        char of[48];
        geometry_label(lab, g, of, sizeof of);
        snprintf(w.what, sizeof w.what, "error of %s%s", of, filled);
    } else {
        snprintf(w.what, sizeof w.what, "%s%s", sl_mode_name(lab->s.mode), filled);
    }
    return w;
}

void sl_hud_mode_line(const sl_lab *lab, char *buf, size_t len)
{
    int d = lab->s.depth;
    if (lab->ov.compare) {
        if (lab->ov.compare_set == SL_COMPARE_MODES)
            snprintf(buf, len, "compare view  depth %d", d);
        else if (lab->ov.compare_set == SL_COMPARE_SHADING)
            /* Its cells are their own modes, not the lab's (seen: "compare
             * shading: flat depth 2" over faceted, Gouraud and Phong). */
            snprintf(buf, len, "compare shading: flat, Gouraud, Phong  depth %d", d);
        else
            snprintf(buf, len, "compare %s: %s  depth %d", sl_compare_set_name(lab->ov.compare_set),
                     sl_mode_name(lab->s.mode), d);
        return;
    }
    shown w = shown_of(lab);
    if (w.reference)
        snprintf(buf, len, "mode %s  depth %d (drawn: the exact sphere)", w.what, d);
    else if (w.subdivided && strncmp(w.what, "error", 5) == 0)
        snprintf(buf, len, "mode %s", w.what); /* the depth is in the label */
    else if (w.subdivided && sl_frame_adaptive(lab, lab->s.mode, NULL))
        /* The adaptive mesh refines itself: the state's depth waits for
         * the uniform subdivision (M). */
        snprintf(buf, len, "mode %s  depth %d (drawn: adaptive)", w.what, d);
    else if (w.subdivided || d == 0)
        snprintf(buf, len, "mode %s  depth %d", w.what, d);
    else if (w.fan)
        /* The fan is drawn as it is at any depth (sl_frame_count: 8
         * triangles), which --stats reports as depth_drawn=0. */
        snprintf(buf, len, "mode %s  depth %d (drawn: 0, the fan)", w.what, d);
    else
        /* The state keeps its depth for subdivide while this mode draws
         * the solid's own faces (slides 54-59): said in the lecture's
         * words, so + and - are no mystery ("depth 2 (drawn: 0, flat
         * mode)" was the code's). */
        snprintf(buf, len, "mode %s  %s, not subdivided (depth %d is subdivide's)", w.what,
                 sl_solid_name(lab->s.solid), d);
}

void sl_hud_title(const sl_lab *lab, char *buf, size_t len)
{
    int d = lab->s.depth;
    if (lab->ov.compare) {
        if (lab->ov.compare_set == SL_COMPARE_MODES)
            snprintf(buf, len, "shading-lab: compare, depth %d", d);
        else
            snprintf(buf, len, "shading-lab: compare %s, depth %d",
                     sl_compare_set_name(lab->ov.compare_set), d);
        return;
    }
    shown w = shown_of(lab);
    if (w.reference)
        snprintf(buf, len, "shading-lab: reference (%sdepth %d unused)",
                 filled_for_line(lab, lab->s.mode) ? "filled, " : "", d);
    else if (w.subdivided && strncmp(w.what, "error", 5) == 0)
        snprintf(buf, len, "shading-lab: %s", w.what);
    else if (w.subdivided || d == 0)
        snprintf(buf, len, "shading-lab: %s, depth %d", w.what, d);
    else
        snprintf(buf, len, "shading-lab: %s, depth %d (drawn: 0)", w.what, d);
}

SL_PRINTF(6, 7)
static void add(sl_hud_item *h, int *n, int max, int priority, sl_ink ink, const char *fmt, ...)
{
    if (*n >= max)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(h[*n].line.text, sizeof h[*n].line.text, fmt, ap);
    va_end(ap);
    h[*n].line.ink = ink;
    h[*n].line.x = h[*n].line.y = 0;
    h[*n].priority = priority;
    ++*n;
}

int sl_hud_items(const sl_lab *lab, const sl_hud_figures *fig, sl_hud_item *h, int max)
{
    int n = 0;
    char mode[128];
    sl_hud_mode_line(lab, mode, sizeof mode);
    add(h, &n, max, 0, SL_INK_TEXT, "%s", mode);
    /* In the compare view of every mode the counts are the subdivided
     * sphere's: the other cells are the 20-face icosahedron; the shading
     * set's faceted and Gouraud cells are that mesh too.  The other sets
     * draw the lab's mode in every cell. */
    bool all_modes = lab->ov.compare && (lab->ov.compare_set == SL_COMPARE_MODES ||
                                         lab->ov.compare_set == SL_COMPARE_SHADING);
    sl_frame f = sl_frame_for(lab, all_modes ? SL_MODE_SUBDIVIDE : lab->s.mode);
    sl_frame_counts c = sl_frame_count(&f);
    /* The adaptive mesh is the view's own: the renderer's counts. */
    const sl_adaptive_info *ad = fig && f.adaptive && fig->adaptive && fig->adaptive->drawn
                                     ? fig->adaptive
                                     : NULL;
    if (ad) {
        c.triangles = ad->triangles;
        c.vertices = ad->vertices;
    }
    /* The reference view draws no mesh (slide 48's equation at every
     * pixel): the depth's counts would read as if it did. */
    if (!all_modes && shown_of(lab).reference)
        add(h, &n, max, 5, SL_INK_TEXT, "no triangles: every pixel lit by the equation");
    else
        add(h, &n, max, 5, SL_INK_TEXT, "%llu triangles  %llu vertices",
            (unsigned long long)c.triangles, (unsigned long long)c.vertices);
    if (ad && ad->interior_rmse >= 0.0)
        add(h, &n, max, 6, SL_INK_TEXT, "adaptive: tolerance %g, interior rmse %.2f, levels 0-%d",
            ad->tolerance, ad->interior_rmse, ad->deepest);
    else if (ad)
        add(h, &n, max, 6, SL_INK_TEXT, "adaptive: tolerance %g, levels 0-%d", ad->tolerance,
            ad->deepest);
    /* Line mode with a per-pixel view: what the view shows is filled
     * (sl_frame_for), the geometry modes draw lines. */
    add(h, &n, max, 6, SL_INK_TEXT, "polygon %s  scene %s",
        !lab->s.line                        ? "fill"
        : f.view == SL_VIEW_ERROR           ? "line (measured filled)"
        : f.view == SL_VIEW_REFERENCE       ? "line (drawn filled)"
                                            : "line",
        lab->s.scene.name);
    /* The light j selected, which y u b k w J change: their messages name
     * it, and so does the HUD, or the keys seem to act on nothing. */
    if (lab->s.scene.object != SL_OBJECT_FAN) {
        int i = lab->s.light_sel >= 0 && lab->s.light_sel < SL_MAX_LIGHTS ? lab->s.light_sel : 0;
        const sl_light *l = &lab->s.scene.lights[i];
        add(h, &n, max, 6, SL_INK_TEXT, "selected light %d (j): %s, %s%s", i, sl_light_kind(l),
            l->enabled ? "on" : "off", sl_light_is_black(l) ? ", black" : "");
    }
    /* The mesh when it is not the lecture's (V M S), so a changed picture
     * names its cause. */
    if (lab->s.normals != SL_NORMALS_MODE || lab->s.solid != SL_SOLID_ICOSAHEDRON ||
        lab->s.subdivision != SL_SUBDIV_PUSH)
        add(h, &n, max, 6, SL_INK_TEXT, "normals %s  %s  %s",
            sl_normals_name(sl_frame_normals(&f)), sl_solid_name(lab->s.solid),
            /* Slide 61's names for its other two methods. */
            lab->s.subdivision == SL_SUBDIV_BISECT     ? "midpoints bisected"
            : lab->s.subdivision == SL_SUBDIV_ADAPTIVE ? "midpoints adaptive"
            : lab->s.subdivision == SL_SUBDIV_CENTRE   ? "computing center"
            : lab->s.subdivision == SL_SUBDIV_ANGLES   ? "bisecting angles"
                                                       : "midpoints pushed");
    if (fig && fig->picture_ms >= 0.0)
        /* Measured in this frame, before this HUD was drawn (glFinish), so
         * the figure is the picture shown, not the one before it. */
        add(h, &n, max, 4, SL_INK_TEXT, "this frame %.1f ms (%.0f fps)", fig->picture_ms,
            fig->picture_ms > 0.0 ? 1000.0 / fig->picture_ms : 0.0);
    if (fig && fig->depth_reason && *fig->depth_reason)
        add(h, &n, max, 7, SL_INK_TEXT, "%s", fig->depth_reason);
    if (fig && fig->error) {
        /* Asked for with e: before the lines the HUD shows unasked (seen
         * at 400x300: e took the figures' room away for the frame time). */
        const sl_error_figures *e = fig->error;
        add(h, &n, max, 3, SL_INK_TEXT, "vs reference: rmse %.2f  max %d  psnr %.1f dB", e->rmse,
            e->max, e->psnr);
        add(h, &n, max, 3, SL_INK_TEXT, "interior rmse %.2f  max %d  silhouette %ld px",
            e->interior_rmse, e->interior_max, e->silhouette_px);
    }
    /* Where llvmpipe departs from the specification the reference follows
     * (reference.h), the difference is the driver's, not the shading's:
     * the views that measure against the reference say so. */
    const char *departure = sl_reference_departure(&lab->s.scene);
    if (departure && (f.view != SL_VIEW_GEOMETRY || (fig && fig->error)))
        add(h, &n, max, 3, SL_INK_MESSAGE, "driver, not shading: %s", departure);
    if (fig && fig->caption && *fig->caption)
        add(h, &n, max, 1, SL_INK_TEXT, "%s", fig->caption);
    if (fig && fig->build && *fig->build)
        add(h, &n, max, 2, SL_INK_MESSAGE, "%s", fig->build);
    if (fig && fig->message && *fig->message)
        add(h, &n, max, 1, SL_INK_MESSAGE, "%s", fig->message);
    /* A view in pages says how to reach the rest for as long as it shows
     * (the key's message says it only for a while). */
    if (fig && fig->pages && *fig->pages)
        add(h, &n, max, 2, SL_INK_DIM, "%s", fig->pages);
    add(h, &n, max, 9, SL_INK_DIM, "h: keys");
    return n;
}

/* --- messages ------------------------------------------------------------ */

void sl_note_set(sl_note *n, const char *text, unsigned long key, double now_ms)
{
    n->set = text && *text;
    snprintf(n->text, sizeof n->text, "%s", text ? text : "");
    n->key = key;
    n->t_ms = now_ms;
}

double sl_note_left_ms(const sl_note *n, unsigned long key, double now_ms)
{
    if (!n->set || n->key != key)
        return 0.0;
    double left = SL_HUD_NOTE_MS - (now_ms - n->t_ms);
    return left > 0.0 ? left : 0.0;
}

const char *sl_note_text(const sl_note *n, unsigned long key, double now_ms)
{
    return sl_note_left_ms(n, key, now_ms) > 0.0 ? n->text : NULL;
}
