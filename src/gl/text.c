/* text.c - TrueType text in legacy GL (see text.h). */
#include "gl/text.h"

#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* --- the atlases ---------------------------------------------------------- */

/* Each face and size is baked once (core/ui/font.c, on the CPU) and kept
 * here; a drawing call uploads its atlas into a texture of its own and
 * deletes it before it returns.  A texture kept between calls would
 * belong to one GL context, and the tests and shading-render make and
 * destroy contexts freely: a kept name could later mean another
 * context's texture.  The upload is one byte a texel (64 KB at scale 1,
 * 1 MB at scale 4) and costs less than the frame it labels.  This cache
 * is the module's only state; sizes beyond SLOTS evict the oldest. */
#define SLOTS 8

typedef struct atlas {
    sl_face face;
    float em;
    int side;
    unsigned long used; /* last use, for eviction */
    unsigned char *pixels;
    sl_glyph glyph[SL_FONT_GLYPHS];
} atlas;

static atlas cache[SLOTS];
static unsigned long clock_ticks;

/* The em a text scale asks for, in quarter pixels so that a scale drawn
 * twice reuses its atlas (any real scale still gets its own size). */
static float em_of(float em)
{
    return roundf(em * 4.0f) / 4.0f;
}

static const atlas *atlas_for(sl_face face, float em)
{
    em = em_of(em);
    atlas *free_slot = NULL, *oldest = &cache[0];
    for (int i = 0; i < SLOTS; i++) {
        atlas *a = &cache[i];
        if (a->pixels && a->face == face && a->em == em) {
            a->used = ++clock_ticks;
            return a;
        }
        if (!a->pixels && !free_slot)
            free_slot = a;
        if (a->used < oldest->used)
            oldest = a;
    }
    atlas *a = free_slot ? free_slot : oldest;
    free(a->pixels);
    memset(a, 0, sizeof *a);
    sl_font f = sl_font_at(face, em);
    for (int side = sl_font_atlas_side(&f); side <= 4096; side *= 2) {
        unsigned char *px = malloc((size_t)side * (size_t)side);
        if (!px)
            return NULL;
        if (sl_font_bake(&f, px, side, a->glyph)) {
            a->face = face;
            a->em = em;
            a->side = side;
            a->pixels = px;
            a->used = ++clock_ticks;
            return a;
        }
        free(px);
    }
    return NULL;
}

/* --- drawing ---------------------------------------------------------------- */

static int index_of(char c)
{
    unsigned char u = (unsigned char)c;
    return u >= SL_FONT_FIRST && u < SL_FONT_FIRST + SL_FONT_GLYPHS ? u - SL_FONT_FIRST
                                                                  : '?' - SL_FONT_FIRST;
}

/* Uploads a's atlas into a texture of its own and sets the state the
 * quads are drawn in; everything changed is pushed, for unbind to pop:
 * the frame after the text is drawn as if none had been. */
static GLuint bind_atlas(const atlas *a)
{
    glPushAttrib(GL_ENABLE_BIT | GL_TEXTURE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT |
                 GL_POLYGON_BIT);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    /* Linear filtering resamples the twice-oversampled columns to the
     * pen's sub-pixel place: smooth edges at every size, no pixel
     * replication. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, a->side, a->side, 0, GL_ALPHA, GL_UNSIGNED_BYTE,
                 a->pixels);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    return tex;
}

static void unbind_atlas(GLuint tex)
{
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(1, &tex);
    glPopClientAttrib();
    glPopAttrib();
}

/* The quads of one run from the pen at (x, y), each glyph advancing by
 * its own width (cell_w 0) or by cell_w pixels; inside glBegin(GL_QUADS). */
static void run_quads(const atlas *a, int cell_w, const sl_text_run *r)
{
    const float inv = 1.0f / (float)a->side;
    float pen = (float)r->x;
    glColor4f(r->rgb[0], r->rgb[1], r->rgb[2], 1.0f);
    for (int i = 0; r->n < 0 ? r->s[i] != '\0' : i < r->n && r->s[i]; i++) {
        const sl_glyph *g = &a->glyph[index_of(r->s[i])];
        /* Each glyph at the half pixel nearest its pen.  The atlas has two
         * columns a pixel, and stb_truetype's packer puts the quad a
         * quarter pixel left of the pen (its oversample shift), so from a
         * half-pixel pen every pixel centre lands on a texel centre: the
         * linear filter returns that texel whatever its weight precision.
         * At any other pen the filter weighs two texels, and GL
         * implementations round those weights differently (WebGL against
         * Mesa: 3 to 8 levels at glyph edges, measured). */
        float at = cell_w > 0 ? (float)(r->x + i * cell_w) : roundf(pen * 2.0f) * 0.5f;
        /* yoff is down from the baseline; GL's y is up. */
        float x0 = at + g->xoff, x1 = at + g->xoff2;
        float y0 = (float)r->y - g->yoff, y1 = (float)r->y - g->yoff2;
        float s0 = g->x0 * inv, s1 = g->x1 * inv, t0 = g->y0 * inv, t1 = g->y1 * inv;
        if (g->x1 > g->x0) {
            glTexCoord2f(s0, t0);
            glVertex2f(x0, y0);
            glTexCoord2f(s0, t1);
            glVertex2f(x0, y1);
            glTexCoord2f(s1, t1);
            glVertex2f(x1, y1);
            glTexCoord2f(s1, t0);
            glVertex2f(x1, y0);
        }
        pen += g->advance;
    }
}

void sl_text_draw_runs(sl_face face, float em, int cell_w, const sl_text_run *runs, int n)
{
    if (n <= 0)
        return;
    const atlas *a = atlas_for(face, em);
    if (!a)
        return;
    GLuint tex = bind_atlas(a);
    glBegin(GL_QUADS);
    for (int i = 0; i < n; i++)
        if (runs[i].s)
            run_quads(a, cell_w, &runs[i]);
    glEnd();
    unbind_atlas(tex);
}

static void draw_run(sl_face face, float em, int cell_w, int x, int y, const char *s,
                     const float rgb[3])
{
    if (!s || !*s)
        return;
    sl_text_run r = {x, y, s, -1, rgb};
    sl_text_draw_runs(face, em, cell_w, &r, 1);
}

void sl_text_draw_face(sl_face face, float em, int x, int y, const char *s, const float rgb[3])
{
    draw_run(face, em, 0, x, y, s, rgb);
}

void sl_text_draw_cells(float em, int cell_w, int x, int y, const char *s, const float rgb[3])
{
    draw_run(SL_FACE_MONO, em, cell_w > 0 ? cell_w : 1, x, y, s, rgb);
}

void sl_text_draw_scaled(int x, int y, const char *s, const float rgb[3], float scale)
{
    draw_run(SL_FACE_SANS, SL_FONT_EM_PX * (scale > 0.0f ? scale : 1.0f), 0, x, y, s, rgb);
}

void sl_text_draw(int x, int y, const char *s, const float rgb[3])
{
    sl_text_draw_scaled(x, y, s, rgb, 1.0f);
}

int sl_text_width(const char *s)
{
    sl_font f = sl_font_at(SL_FACE_SANS, SL_FONT_EM_PX);
    return sl_font_width(&f, s);
}

void sl_text_begin(int w, int h)
{
    sl_text_begin_in(0, 0, w, h);
}

void sl_text_begin_in(int x, int y, int w, int h)
{
    if (w < 1)
        w = 1;
    if (h < 1)
        h = 1;
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(x, x + w, y, y + h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

void sl_text_panel(int x, int y, int w, int h, const float rgba[4])
{
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT | GL_ENABLE_BIT);
    glDisable(GL_TEXTURE_2D);
    if (rgba[3] < 1.0f) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glColor4fv(rgba);
    glRecti(x, y, x + w, y + h);
    glPopAttrib();
}

const float *sl_text_ink(sl_ink ink)
{
    static const float rgb[SL_INK_COUNT][3] = {
        [SL_INK_TEXT] = {1.0f, 1.0f, 1.0f},    [SL_INK_DIM] = {0.7f, 0.7f, 0.7f},
        [SL_INK_MESSAGE] = {1.0f, 0.85f, 0.2f}, [SL_INK_KEY] = {0.5f, 0.9f, 1.0f},
    };
    return rgb[ink >= 0 && ink < SL_INK_COUNT ? ink : SL_INK_TEXT];
}

void sl_text_draw_layout(const sl_layout *L)
{
    /* Translucent black behind the HUD keeps it legible on the lit
     * sphere, the black background and the wireframe alike; the help
     * has a side of the window to itself. */
    static const float hud[4] = {0.0f, 0.0f, 0.0f, 0.7f};
    static const float side[4] = {0.06f, 0.06f, 0.08f, 1.0f};
    static const float rule[4] = {0.35f, 0.35f, 0.35f, 1.0f};
    sl_text_begin(L->w, L->h);
    for (int i = 0; i < L->nboxes; i++) {
        const sl_box *b = &L->boxes[i];
        if (L->box_kind[i] != SL_BOX_CODE)
            sl_text_panel(b->x, b->y, b->w, b->h, L->box_kind[i] == SL_BOX_HUD ? hud : side);
        /* A rule between the caption's band and the picture below it. */
        if (L->box_kind[i] == SL_BOX_CAPTION)
            sl_text_panel(b->x, b->y, b->w, 1, rule);
    }
    /* One upload for every line of the layout. */
    sl_text_run runs[SL_LAYOUT_MAX_LINES];
    int n = 0;
    for (int i = 0; i < L->nlines; i++) {
        const sl_text_line *t = &L->lines[i];
        if (t->kind != SL_BOX_CODE)
            runs[n++] = (sl_text_run){t->x, t->y, t->text, -1, sl_text_ink(t->ink)};
    }
    sl_text_draw_runs(SL_FACE_SANS, SL_FONT_EM_PX * L->scale, 0, runs, n);
}
