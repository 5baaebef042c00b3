/* font.c - the embedded typefaces, measured and baked (see font.h).  The
 * one file that compiles stb_truetype's implementation. */
#include "core/ui/font.h"

#include <math.h>
#include <string.h>

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

/* cmake/embed_binary.cmake's output, in the build directory. */
extern const unsigned char sl_font_sans[];
extern const size_t sl_font_sans_size;
extern const unsigned char sl_font_mono[];
extern const size_t sl_font_mono_size;

const unsigned char *sl_face_data(sl_face face, size_t *size)
{
    bool mono = face == SL_FACE_MONO;
    if (size)
        *size = mono ? sl_font_mono_size : sl_font_sans_size;
    return mono ? sl_font_mono : sl_font_sans;
}

static float clamp_em(float em)
{
    return !(em >= 1.0f) ? 1.0f : em > 512.0f ? 512.0f : em;
}

/* The embedded files are DejaVu's own and parse: a failure here is a
 * broken build, and the metrics fall back to nothing drawn. */
static bool open_face(sl_face face, stbtt_fontinfo *info)
{
    const unsigned char *data = sl_face_data(face, NULL);
    return stbtt_InitFont(info, data, stbtt_GetFontOffsetForIndex(data, 0)) != 0;
}

sl_font sl_font_at(sl_face face, float em)
{
    sl_font f;
    memset(&f, 0, sizeof f);
    f.face = face == SL_FACE_MONO ? SL_FACE_MONO : SL_FACE_SANS;
    f.em = clamp_em(em);
    stbtt_fontinfo info;
    if (!open_face(f.face, &info))
        return f;
    float s = stbtt_ScaleForMappingEmToPixels(&info, f.em);
    int asc, desc, gap;
    stbtt_GetFontVMetrics(&info, &asc, &desc, &gap);
    f.ascent = (float)asc * s;
    f.descent = (float)-desc * s;
    int x0, y0, x1, y1;
    if (stbtt_GetCodepointBox(&info, 'H', &x0, &y0, &x1, &y1))
        f.cap = (float)y1 * s;
    for (int i = 0; i < SL_FONT_GLYPHS; i++) {
        int gx0, gy0, gx1, gy1;
        if (stbtt_GetCodepointBox(&info, SL_FONT_FIRST + i, &gx0, &gy0, &gx1, &gy1)) {
            f.ink_top = (float)gy1 * s > f.ink_top ? (float)gy1 * s : f.ink_top;
            f.ink_bottom = (float)-gy0 * s > f.ink_bottom ? (float)-gy0 * s : f.ink_bottom;
        }
        int adv, lsb;
        stbtt_GetCodepointHMetrics(&info, SL_FONT_FIRST + i, &adv, &lsb);
        /* The same product stb_truetype's packer stores as xadvance. */
        f.advance[i] = s * (float)adv;
    }
    return f;
}

static int glyph_index(char c)
{
    unsigned char u = (unsigned char)c;
    return u >= SL_FONT_FIRST && u < SL_FONT_FIRST + SL_FONT_GLYPHS ? u - SL_FONT_FIRST
                                                                  : '?' - SL_FONT_FIRST;
}

float sl_font_width_n(const sl_font *f, const char *s, size_t n)
{
    float w = 0.0f;
    for (size_t i = 0; i < n && s[i]; i++)
        w += f->advance[glyph_index(s[i])];
    return w;
}

int sl_font_width(const sl_font *f, const char *s)
{
    /* A hair under a whole pixel is that pixel: float sums of advances
     * must not grow a box by one for rounding noise. */
    return (int)ceilf(sl_font_width_n(f, s, strlen(s)) - 1e-3f);
}

int sl_font_atlas_side(const sl_font *f)
{
    stbtt_fontinfo info;
    if (!open_face(f->face, &info))
        return 64;
    float s = stbtt_ScaleForMappingEmToPixels(&info, f->em);
    long area = 0;
    for (int i = 0; i < SL_FONT_GLYPHS; i++) {
        int x0, y0, x1, y1;
        stbtt_GetCodepointBitmapBox(&info, SL_FONT_FIRST + i, s * SL_FONT_OVERSAMPLE, s, &x0, &y0,
                                    &x1, &y1);
        area += (long)(x1 - x0 + SL_FONT_OVERSAMPLE + 2) * (y1 - y0 + 2);
    }
    /* The packer wastes some room between rows: ask for a third more. */
    int side = 64;
    while ((long)side * side < area + area / 3 && side < 8192)
        side *= 2;
    return side;
}

bool sl_font_bake(const sl_font *f, unsigned char *pixels, int side, sl_glyph out[SL_FONT_GLYPHS])
{
    memset(pixels, 0, (size_t)side * (size_t)side);
    stbtt_pack_context pc;
    stbtt_packedchar pk[SL_FONT_GLYPHS];
    if (!stbtt_PackBegin(&pc, pixels, side, side, 0, 1, NULL))
        return false;
    /* Two samples a pixel across: the pen lands between pixels, so a
     * string is as wide as its advances say (font.h) at every size. */
    stbtt_PackSetOversampling(&pc, SL_FONT_OVERSAMPLE, 1);
    int ok = stbtt_PackFontRange(&pc, sl_face_data(f->face, NULL), 0, STBTT_POINT_SIZE(f->em),
                                 SL_FONT_FIRST, SL_FONT_GLYPHS, pk);
    stbtt_PackEnd(&pc);
    if (!ok)
        return false;
    for (int i = 0; i < SL_FONT_GLYPHS; i++) {
        sl_glyph g = {pk[i].x0, pk[i].y0, pk[i].x1, pk[i].y1, pk[i].xoff, pk[i].yoff,
                      pk[i].xoff2, pk[i].yoff2, pk[i].xadvance};
        out[i] = g;
    }
    return true;
}
