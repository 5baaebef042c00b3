/* textbox.c - boxes, lines and words of the window's text (see textbox.h). */
#include "core/ui/textbox.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* --- boxes --------------------------------------------------------------- */

bool sl_box_overlap(sl_box a, sl_box b)
{
    if (a.w <= 0 || a.h <= 0 || b.w <= 0 || b.h <= 0)
        return false;
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

bool sl_box_inside(sl_box in, sl_box out)
{
    return in.x >= out.x && in.y >= out.y && in.x + in.w <= out.x + out.w &&
           in.y + in.h <= out.y + out.h;
}

bool sl_box_meets_disc(sl_box b, int cx, int cy, int r)
{
    if (b.w <= 0 || b.h <= 0)
        return false;
    /* The point of the box nearest the centre; pixel (x, y) spans x..x+1. */
    double nx = cx < b.x ? b.x : cx > b.x + b.w ? b.x + b.w : cx;
    double ny = cy < b.y ? b.y : cy > b.y + b.h ? b.y + b.h : cy;
    double dx = nx - cx, dy = ny - cy;
    return dx * dx + dy * dy < (double)r * r;
}

sl_box sl_box_make(int x, int y, int w, int h)
{
    sl_box b = {x, y, w < 0 ? 0 : w, h < 0 ? 0 : h};
    return b;
}

/* --- words --------------------------------------------------------------- */

sl_text_metrics sl_text_metrics_for(float scale)
{
    sl_text_metrics m;
    m.scale = scale;
    m.font = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX * scale);
    /* The mean advance of the lower-case letters and the space. */
    float sum = m.font.advance[0];
    for (char c = 'a'; c <= 'z'; c++)
        sum += m.font.advance[c - SL_FONT_FIRST];
    m.cw = (int)ceilf(sum / 27.0f);
    if (m.cw < 1)
        m.cw = 1;
    m.lh = (int)lroundf(SL_HUD_LINE_H * scale);
    m.pad = (int)lroundf(SL_HUD_PAD * scale);
    return m;
}

int sl_code_cell_w(float scale)
{
    sl_font f = sl_font_at(SL_FACE_MONO, SL_FONT_EM_PX * (scale > 0.0f ? scale : 1.0f));
    int w = (int)lroundf(f.advance['0' - SL_FONT_FIRST]);
    return w < 1 ? 1 : w;
}

float sl_code_em(int cell_w)
{
    sl_font f = sl_font_at(SL_FACE_MONO, SL_FONT_EM_PX);
    return SL_FONT_EM_PX * (float)cell_w / f.advance['0' - SL_FONT_FIRST];
}

int sl_text_px(const sl_text_metrics *m, const char *s)
{
    return sl_font_width(&m->font, s);
}

int sl_text_cells(const sl_text_metrics *m, const char *s)
{
    return (sl_text_px(m, s) + m->cw - 1) / m->cw;
}

/* How many bytes of p fit in avail pixels and cap bytes. */
static int fit_bytes(const sl_font *f, const char *p, float avail, int cap)
{
    float w = 0.0f;
    int k = 0;
    while (p[k] && k < cap) {
        float nw = w + sl_font_width_n(f, p + k, 1);
        if (nw > avail + 1e-3f)
            break;
        w = nw;
        k++;
    }
    return k;
}

int sl_wrap(const sl_text_metrics *m, const char *text, int width, int indent,
            char (*out)[SL_HUD_TEXT_MAX], int max)
{
    const sl_font *f = &m->font;
    const float space = f->advance[0];
    if (width < indent * space + 4 * m->cw || indent > SL_HUD_TEXT_MAX / 2)
        return 1 << 20;
    int n = 0;
    const char *p = text;
    bool first = true;
    while (*p || first) {
        if (!first)
            while (*p == ' ')
                p++;
        if (!*p && !first)
            break;
        int lead = first ? 0 : indent;
        int cap = SL_HUD_TEXT_MAX - 1 - lead;
        int len = (int)strlen(p), take, skip;
        int k = fit_bytes(f, p, (float)width - lead * space, cap);
        if (k >= len) {
            take = len;
            skip = len;
        } else {
            take = -1;
            /* A space right after what fits ends the line there too. */
            for (int i = k; i > 0; i--)
                if (p[i] == ' ') {
                    take = i;
                    break;
                }
            if (take > 0) {
                skip = take + 1;
            } else {
                for (int i = k - 1; i > 0 && take < 0; i--)
                    if (p[i] == '/')
                        take = i + 1;
                if (take < 0)
                    take = k > 0 ? k : 1;
                skip = take;
            }
        }
        while (take > 0 && p[take - 1] == ' ')
            take--;
        if (out && n < max)
            snprintf(out[n], SL_HUD_TEXT_MAX, "%*s%.*s", lead, "", take, p);
        n++;
        p += skip;
        first = false;
    }
    return n;
}

/* The widest run of s between breaks, in units of m->cw: spaces, and
 * slashes too when slash is set (the slash stays with the part before). */
static int widest_run(const sl_text_metrics *m, const char *s, bool slash)
{
    float best = 0.0f, run = 0.0f;
    for (; *s; s++) {
        run = *s == ' ' ? 0.0f : run + sl_font_width_n(&m->font, s, 1);
        best = run > best ? run : best;
        if (slash && *s == '/')
            run = 0.0f;
    }
    return (int)ceilf(best / (float)m->cw - 1e-4f);
}

int sl_longest_run(const sl_text_metrics *m, const char *s)
{
    return widest_run(m, s, true);
}

void sl_first_word(const char *text, char out[SL_HUD_TEXT_MAX])
{
    size_t n = strcspn(text, " ");
    if (n > SL_HUD_TEXT_MAX - 1)
        n = SL_HUD_TEXT_MAX - 1;
    memcpy(out, text, n);
    out[n] = '\0';
}

int sl_longest_word(const sl_text_metrics *m, const char *s)
{
    return widest_run(m, s, false);
}

/* --- placing text ---------------------------------------------------------- */

void sl_layout_add_line(sl_layout *L, const sl_text_metrics *m, int x, int slot_top,
                        const char *text,
                     sl_ink ink, sl_box_kind kind)
{
    if (L->nlines >= SL_LAYOUT_MAX_LINES)
        return;
    sl_text_line *t = &L->lines[L->nlines++];
    t->x = x;
    /* The glyph's cell sits one row of air below the slot's top. */
    t->y = slot_top - (int)lroundf((1 + SL_HUD_GLYPH_H - SL_HUD_DESCENT) * m->scale);
    t->ink = ink;
    t->kind = kind;
    size_t n = strlen(text);
    if (n > sizeof t->text - 1)
        n = sizeof t->text - 1;
    memcpy(t->text, text, n);
    t->text[n] = '\0';
}

void sl_layout_add_box(sl_layout *L, sl_box b, sl_box_kind kind)
{
    if (L->nboxes >= SL_LAYOUT_MAX_BOXES || b.w <= 0 || b.h <= 0)
        return;
    L->box_kind[L->nboxes] = kind;
    L->boxes[L->nboxes++] = b;
}

