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

int sl_wrap(const char *text, int width, int indent, char (*out)[SL_HUD_TEXT_MAX], int max)
{
    if (width > SL_HUD_TEXT_MAX - 1)
        width = SL_HUD_TEXT_MAX - 1;
    if (width < indent + 4)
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
        int avail = width - lead;
        int len = (int)strlen(p), take, skip;
        if (len <= avail) {
            take = len;
            skip = len;
        } else {
            take = -1;
            for (int i = avail; i > 0; i--)
                if (p[i] == ' ') {
                    take = i;
                    break;
                }
            if (take > 0) {
                skip = take + 1;
            } else {
                for (int i = avail - 1; i > 0 && take < 0; i--)
                    if (p[i] == '/')
                        take = i + 1;
                if (take < 0)
                    take = avail;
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

int sl_longest_run(const char *s)
{
    int best = 0, run = 0;
    for (; *s; s++) {
        run = *s == ' ' ? 0 : run + 1;
        best = run > best ? run : best;
        if (*s == '/')
            run = 0;
    }
    return best;
}

int sl_longest_word(const char *s)
{
    int best = 0, run = 0;
    for (; *s; s++) {
        run = *s == ' ' ? 0 : run + 1;
        best = run > best ? run : best;
    }
    return best;
}

/* --- placing text ---------------------------------------------------------- */

sl_text_metrics sl_text_metrics_for(float scale)
{
    sl_text_metrics m;
    m.scale = scale;
    m.cw = (int)lroundf(SL_HUD_CHAR_W * scale);
    m.lh = (int)lroundf(SL_HUD_LINE_H * scale);
    m.pad = (int)lroundf(SL_HUD_PAD * scale);
    return m;
}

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

