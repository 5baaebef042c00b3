/*
 * test_pixel_views.c - the reference and error views through the
 * renderer's view cache: a cached frame is the fresh one, byte for byte;
 * every field of the key invalidates it and nothing else does; the
 * compare view's two cells stay cached side by side; the gizmo never
 * enters the measured geometry; the image is drawn in parts that hold
 * every pixel that is not black (a reference's in its coverage's
 * rectangle); the geometry never covers a pixel
 * outside the rectangle the error view reads back.  Recomputations are counted by the
 * cache's own counter (view_cache.h: computed[view]).
 */
#include "sl_test.h"

#include <stdlib.h>

#include "core/image/golden.h"
#include "platform/headless.h"
#include "gl/lab_frame.h"
#include "gl/pixel_views.h"
#include "gl/readback.h"
#include "gl/render.h"
#include "gl/view_cache.h"

#define SIZE 160

static sl_scene scene;

static int setup(void **state)
{
    (void)state;
    return sl_scene_preset("highlight", &scene) ? 0 : -1;
}

static sl_frame view_frame(sl_frame_view view)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &scene;
    f.rot_x = 20.0f;
    f.rot_y = 30.0f;
    f.depth = 3;
    f.path = SL_DRAW_DLIST;
    f.view = view;
    return f;
}

static long computed(sl_renderer *r, sl_frame_view v)
{
    return sl_renderer_views(r)->computed[v];
}

/* Draws f at (x, y, w, h) and reads that rectangle back. */
static sl_image draw(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h)
{
    char err[256];
    sl_image img = {0};
    if (!sl_render_view(r, f, x, y, w, h, err, sizeof err) ||
        !sl_read_rgb(x, y, w, h, &img, err, sizeof err))
        fail_msg("%s", err);
    return img;
}

static void cached_frame_equals_a_fresh_one(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    for (int v = SL_VIEW_REFERENCE; v <= SL_VIEW_ERROR; v++) {
        sl_frame f = view_frame((sl_frame_view)v);
        sl_renderer *r = sl_renderer_create(), *fresh = sl_renderer_create();
        sl_image first = draw(r, &f, 0, 0, SIZE, SIZE);
        long n = computed(r, f.view);
        sl_image again = draw(r, &f, 0, 0, SIZE, SIZE);
        assert_int_equal(computed(r, f.view), n); /* drawn from the cache */
        sl_image other = draw(fresh, &f, 0, 0, SIZE, SIZE);
        assert_int_equal(sl_image_compare(&again, &first).verdict, SL_CMP_EXACT);
        assert_int_equal(sl_image_compare(&again, &other).verdict, SL_CMP_EXACT);
        if (f.view == SL_VIEW_REFERENCE) {
            /* Drawn in parts over the clear: the reference, every pixel. */
            sl_image ref = {0};
            assert_true(sl_reference_image(f.scene, f.rot_x, f.rot_y, SIZE, SIZE, &ref, NULL, err,
                                           sizeof err));
            assert_int_equal(sl_image_compare(&again, &ref).verdict, SL_CMP_EXACT);
            sl_image_free(&ref);
        }
        sl_image_free(&first);
        sl_image_free(&again);
        sl_image_free(&other);
        sl_renderer_destroy(r, true);
        sl_renderer_destroy(fresh, true);
    }
    sl_headless_destroy(ctx);
}

/* The window's frame in the error view with the e figures on: the
 * figures, then the picture.  Each new rotation computes the reference
 * once and the heat map once, and the figures are those of the geometry
 * measured on its own against the reference. */
static void a_rotation_computes_the_reference_once(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame f = view_frame(SL_VIEW_ERROR);
    for (int k = 1; k <= 5; k++) {
        f.rot_y += 7.0f;
        long refs = computed(r, SL_VIEW_REFERENCE), errs = computed(r, SL_VIEW_ERROR);
        sl_error_figures fig, again;
        assert_true(sl_render_error_figures(r, &f, SIZE, SIZE, &fig, err, sizeof err));
        sl_image img = draw(r, &f, 0, 0, SIZE, SIZE);
        assert_true(sl_render_error_figures(r, &f, SIZE, SIZE, &again, err, sizeof err));
        assert_int_equal(computed(r, SL_VIEW_REFERENCE), refs + 1);
        assert_int_equal(computed(r, SL_VIEW_ERROR), errs + 1);
        assert_memory_equal(&fig, &again, sizeof fig);
        /* The geometry's own figures, by a renderer of its own. */
        sl_renderer *fresh = sl_renderer_create();
        sl_frame g = f;
        g.view = SL_VIEW_GEOMETRY;
        sl_error_figures own;
        assert_true(sl_render_error_figures(fresh, &g, SIZE, SIZE, &own, err, sizeof err));
        assert_memory_equal(&fig, &own, sizeof fig);
        assert_true(fig.covered_px > 1000 && fig.rmse > 0.0);
        sl_renderer_destroy(fresh, true);
        sl_image_free(&img);
    }
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

typedef struct change {
    const char *field;
    bool error_only;   /* a field of the compared geometry */
    int x, y, w, h;    /* the viewport */
    void (*apply)(sl_frame *f, sl_scene *s);
} change;

static void ch_rot_x(sl_frame *f, sl_scene *s) { (void)s; f->rot_x += 5.0f; }
static void ch_rot_y(sl_frame *f, sl_scene *s) { (void)s; f->rot_y -= 5.0f; }
static void ch_camera(sl_frame *f, sl_scene *s) { (void)s; f->camera.yaw = 10.0f; }
static void ch_scene(sl_frame *f, sl_scene *s) { (void)f; s->lights[0].diffuse[1] *= 0.5f; }
static void ch_depth(sl_frame *f, sl_scene *s) { (void)s; f->depth = 4; }
static void ch_faceted(sl_frame *f, sl_scene *s) { (void)s; f->faceted = true; }
static void ch_line(sl_frame *f, sl_scene *s) { (void)s; f->line = true; }
static void ch_cull(sl_frame *f, sl_scene *s) { (void)s; f->no_cull = true; }
static void ch_none(sl_frame *f, sl_scene *s) { (void)f; (void)s; }

/* Every field of sl_view_key, one change each: the view's pixels are
 * computed again, once.  Then the draw path and the gizmo, which the
 * pixels do not depend on: nothing is computed. */
static void each_key_field_invalidates(void **state)
{
    (void)state;
    static const change changes[] = {
        {"rot_x", false, 0, 0, SIZE, SIZE, ch_rot_x},
        {"rot_y", false, 0, 0, SIZE, SIZE, ch_rot_y},
        {"camera", false, 0, 0, SIZE, SIZE, ch_camera},
        {"scene", false, 0, 0, SIZE, SIZE, ch_scene},
        {"w", false, 0, 0, SIZE - 20, SIZE, ch_none},
        {"h", false, 0, 0, SIZE, SIZE - 20, ch_none},
        {"x", true, 20, 0, SIZE - 20, SIZE - 20, ch_none},
        {"y", true, 0, 20, SIZE - 20, SIZE - 20, ch_none},
        {"depth", true, 0, 0, SIZE, SIZE, ch_depth},
        {"faceted", true, 0, 0, SIZE, SIZE, ch_faceted},
        {"line", true, 0, 0, SIZE, SIZE, ch_line},
        {"culls", true, 0, 0, SIZE, SIZE, ch_cull},
    };
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    const sl_scene keep = scene;
    for (int v = SL_VIEW_REFERENCE; v <= SL_VIEW_ERROR; v++) {
        for (size_t i = 0; i < sizeof changes / sizeof changes[0]; i++) {
            const change *c = &changes[i];
            /* x and y are the same size as each other's base: compare with
             * a base frame of that size. */
            int bw = c->x || c->y ? SIZE - 20 : SIZE, bh = c->x || c->y ? SIZE - 20 : SIZE;
            sl_renderer *r = sl_renderer_create();
            scene = keep;
            sl_frame f = view_frame((sl_frame_view)v);
            sl_image a = draw(r, &f, 0, 0, bw, bh);
            long n = computed(r, f.view);
            assert_int_equal(n, 1);
            c->apply(&f, &scene);
            sl_image b = draw(r, &f, c->x, c->y, c->w, c->h);
            bool expect = v == SL_VIEW_ERROR || !c->error_only;
            if (computed(r, f.view) != n + (expect ? 1 : 0))
                fail_msg("%s view, %s changed: computed %ld times, expected %ld",
                         v == SL_VIEW_ERROR ? "error" : "reference", c->field,
                         computed(r, f.view), n + (expect ? 1 : 0));
            sl_image_free(&a);
            sl_image_free(&b);
            sl_renderer_destroy(r, true);
        }
        sl_renderer *r = sl_renderer_create();
        scene = keep;
        sl_frame f = view_frame((sl_frame_view)v);
        sl_image a = draw(r, &f, 0, 0, SIZE, SIZE);
        f.path = SL_DRAW_VBO;
        f.gizmo = true;
        sl_image b = draw(r, &f, 0, 0, SIZE, SIZE);
        assert_int_equal(computed(r, f.view), 1);
        sl_image_free(&a);
        sl_image_free(&b);
        sl_renderer_destroy(r, true);
    }
    scene = keep;
    sl_headless_destroy(ctx);
}

/* The compare view draws a reference and an error cell every frame: both
 * stay cached, and the error cell uses the reference it shares. */
static void compare_cells_stay_cached(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(2 * SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame ref = view_frame(SL_VIEW_REFERENCE), er = view_frame(SL_VIEW_ERROR);
    for (int k = 0; k < 3; k++) {
        sl_image a = draw(r, &ref, 0, 0, SIZE, SIZE);
        sl_image b = draw(r, &er, SIZE, 0, SIZE, SIZE);
        sl_image_free(&a);
        sl_image_free(&b);
    }
    assert_int_equal(computed(r, SL_VIEW_REFERENCE), 1);
    assert_int_equal(computed(r, SL_VIEW_ERROR), 1);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* The error view measures the geometry without the gizmo's lines. */
static void the_gizmo_is_not_measured(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_scene keep = scene;
    assert_true(sl_scene_preset("spot", &scene)); /* a cone across the sphere */
    sl_frame f = view_frame(SL_VIEW_ERROR);
    sl_renderer *r = sl_renderer_create(), *g = sl_renderer_create();
    sl_image plain = draw(r, &f, 0, 0, SIZE, SIZE);
    f.gizmo = true;
    sl_image with = draw(g, &f, 0, 0, SIZE, SIZE);
    assert_int_equal(sl_image_compare(&with, &plain).verdict, SL_CMP_EXACT);
    /* ... while over the geometry it is drawn. */
    f.view = SL_VIEW_GEOMETRY;
    sl_image geo_with = draw(g, &f, 0, 0, SIZE, SIZE);
    f.gizmo = false;
    sl_image geo = draw(g, &f, 0, 0, SIZE, SIZE);
    assert_int_not_equal(sl_image_compare(&geo_with, &geo).verdict, SL_CMP_EXACT);
    sl_image_free(&plain);
    sl_image_free(&with);
    sl_image_free(&geo_with);
    sl_image_free(&geo);
    sl_renderer_destroy(r, true);
    sl_renderer_destroy(g, true);
    scene = keep;
    sl_headless_destroy(ctx);
}

/* Yellow pixels of img: the gizmo's, over a sphere that has none. */
static long yellow_pixels(const sl_image *img)
{
    long n = 0;
    for (size_t i = 0; i < (size_t)img->width * (size_t)img->height; i++) {
        const uint8_t *p = img->pixels + 3 * i;
        n += p[0] > 200 && p[1] > 200 && p[2] < 80;
    }
    return n;
}

/* On a projector the gizmo's lines are as thick as the text is large
 * (2.5, drawn 3 pixels at 1280x960): twice the size doubles a 1-pixel
 * line's pixels, and a 3-pixel line has about six times as many. */
static void the_gizmo_grows_on_a_projector(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(1280, 960, err, sizeof err);
    assert_non_null(ctx);
    sl_scene keep = scene;
    assert_true(sl_scene_preset("point", &scene)); /* a cross beside the sphere */
    sl_frame f = view_frame(SL_VIEW_GEOMETRY);
    f.gizmo = true;
    sl_renderer *r = sl_renderer_create();
    sl_image small = draw(r, &f, 0, 0, 640, 480);
    sl_image big = draw(r, &f, 0, 0, 1280, 960);
    long ys = yellow_pixels(&small), yb = yellow_pixels(&big);
    if (ys < 20 || yb < 4 * ys)
        fail_msg("gizmo pixels: %ld at 640x480, %ld at 1280x960 (expected over 4 times as many)",
                 ys, yb);
    sl_image_free(&small);
    sl_image_free(&big);
    sl_renderer_destroy(r, true);
    scene = keep;
    sl_headless_destroy(ctx);
}

/* A copy of img, kept while the cache takes img over. */
static sl_image copy_of(const sl_image *img)
{
    char err[256];
    sl_image c = {0};
    if (!sl_image_alloc(&c, img->width, img->height, err, sizeof err))
        fail_msg("%s", err);
    memcpy(c.pixels, img->pixels, 3 * (size_t)img->width * (size_t)img->height);
    return c;
}

/* The parts an entry is drawn in hold every pixel that is not black, and
 * for a disc and a bar at the right edge (the heat map's layout) they are
 * two rectangles covering well under the whole image. */
/* A key of its own for each rotation. */
static sl_view_key key_at(float rot_x)
{
    sl_view_key k;
    sl_view_key_init(&k);
    k.rot_x = rot_x;
    return k;
}

/* The buffers of the entry a put replaces go to the caller (who then
 * puts them back under the new key), when they have the picture's size;
 * otherwise the cache is left alone. */
static void recycle_takes_the_replaced_entrys_buffers(void **state)
{
    (void)state;
    char err[256];
    sl_view_cache c;
    sl_view_cache_init(&c);
    uint8_t *pixels[SL_VIEW_CACHE_SLOTS], *covs[SL_VIEW_CACHE_SLOTS], *rgbas[SL_VIEW_CACHE_SLOTS];
    sl_view_key k;
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        sl_image img = {0};
        assert_true(sl_image_alloc(&img, 8, 6, err, sizeof err));
        pixels[i] = img.pixels;
        covs[i] = calloc(8 * 6, 1);
        rgbas[i] = calloc(4 * 8 * 6, 1);
        k = key_at((float)i);
        sl_view_cache_put(&c, &k, &img, covs[i], rgbas[i], NULL);
    }
    /* Used since: every entry but the second (rot_x 1). */
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        k = key_at((float)i);
        if (i != 1)
            assert_non_null(sl_view_cache_find(&c, &k));
    }
    const sl_view_key fresh = key_at(99.0f);
    sl_image img;
    uint8_t *cov, *rgba;
    /* Another size: nothing taken, nothing dropped. */
    sl_view_cache_recycle(&c, &fresh, 9, 6, &img, &cov, &rgba);
    assert_null(img.pixels);
    assert_null(cov);
    assert_null(rgba);
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        k = key_at((float)i);
        assert_non_null(sl_view_cache_find(&c, &k));
    }
    /* The same size: the entry used longest ago, the second, hands over
     * its three buffers and is gone; the others stay. */
    k = key_at(0.0f);
    assert_non_null(sl_view_cache_find(&c, &k)); /* now the second is oldest again */
    sl_view_cache_recycle(&c, &fresh, 8, 6, &img, &cov, &rgba);
    assert_ptr_equal(img.pixels, pixels[1]);
    assert_ptr_equal(cov, covs[1]);
    assert_ptr_equal(rgba, rgbas[1]);
    assert_int_equal(img.width, 8);
    assert_int_equal(img.height, 6);
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        k = key_at((float)i);
        if (i == 1)
            assert_null(sl_view_cache_find(&c, &k));
        else
            assert_non_null(sl_view_cache_find(&c, &k));
    }
    /* Put back under the new key, they are its entry's. */
    const sl_view_entry *e = sl_view_cache_put(&c, &fresh, &img, cov, rgba, NULL);
    assert_ptr_equal(e->img.pixels, pixels[1]);
    assert_ptr_equal(sl_view_cache_find(&c, &fresh), e);
    sl_view_cache_free(&c);
}

/* A renderer whose reference and error entries are computed again and
 * again into recycled buffers draws what a fresh renderer draws, while
 * the disc changes its outline (a squashing scale, perspective): a
 * pixel a picture no longer covers is not left from the one before. */
static void frames_on_recycled_buffers_are_fresh_frames(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    for (int k = 0; k < 12; k++) {
        sl_frame f = view_frame(k % 3 == 2 ? SL_VIEW_ERROR : SL_VIEW_REFERENCE);
        f.rot_y += 9.0f * (float)k;
        scene.scale[0] = k % 2 ? 0.55f : 1.0f;
        f.camera.projection = k % 4 == 3 ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
        f.camera.yaw = k % 4 == 3 ? 35.0f : 0.0f;
        sl_image got = draw(r, &f, 0, 0, SIZE, SIZE);
        sl_renderer *fresh = sl_renderer_create();
        sl_image want = draw(fresh, &f, 0, 0, SIZE, SIZE);
        if (sl_image_compare(&got, &want).verdict != SL_CMP_EXACT)
            fail_msg("frame %d (%s, scale x %.2f) differs from a fresh renderer's", k,
                     f.view == SL_VIEW_ERROR ? "error" : "reference", (double)scene.scale[0]);
        sl_renderer_destroy(fresh, true);
        sl_image_free(&got);
        sl_image_free(&want);
    }
    scene.scale[0] = 1.0f;
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static void parts_hold_every_lit_pixel(void **state)
{
    (void)state;
    char err[256];
    const int w = 300, h = 200;
    sl_image img = {0};
    assert_true(sl_image_alloc(&img, w, h, err, sizeof err));
    memset(img.pixels, 0, (size_t)w * h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            bool disc = (x - 120) * (x - 120) + (y - 90) * (y - 90) < 60 * 60;
            bool bar = x >= w - 12;
            if (disc || bar)
                img.pixels[3 * ((size_t)y * w + x) + (x + y) % 3] = 1;
        }
    sl_image keep = copy_of(&img);
    sl_view_cache c;
    sl_view_cache_init(&c);
    sl_view_key k;
    sl_view_key_init(&k);
    const sl_view_entry *e = sl_view_cache_put(&c, &k, &img, NULL, NULL, NULL);
    assert_false(e->drawable);
    e = sl_view_cache_drawable(&c, e, NULL);
    assert_true(e->drawable);
    assert_int_equal(e->n_parts, 2);
    long area = 0;
    for (int i = 0; i < e->n_parts; i++)
        area += (long)e->parts[i].w * e->parts[i].h;
    assert_true(area < (long)w * h / 2);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const uint8_t *p = keep.pixels + 3 * ((size_t)y * w + x);
            if (!(p[0] | p[1] | p[2]))
                continue;
            bool in = false;
            for (int i = 0; i < e->n_parts; i++) {
                const sl_view_part *q = &e->parts[i];
                in |= x >= q->x && x < q->x + q->w && y >= q->y && y < q->y + q->h;
            }
            if (!in)
                fail_msg("pixel (%d,%d) is in no part", x, y);
            /* What is drawn: the pixel, opaque. */
            const uint8_t *q = e->rgba + 4 * ((size_t)y * w + x);
            if (memcmp(q, p, 3) != 0 || q[3] != 255)
                fail_msg("pixel (%d,%d) is %d,%d,%d,%d in the RGBA copy, expected %d,%d,%d,255", x,
                         y, q[0], q[1], q[2], q[3], p[0], p[1], p[2]);
        }
    sl_image_free(&keep);
    sl_view_cache_free(&c);
}

/* The heat map goes over the geometry frame it measures, so its parts
 * hold every pixel the geometry covered, black in the map or not (a
 * pixel with no error is black there): a mask's blob away from the lit
 * pixels makes a part of its own. */
static void parts_hold_the_mask(void **state)
{
    (void)state;
    char err[256];
    const int w = 200, h = 100;
    sl_image img = {0};
    assert_true(sl_image_alloc(&img, w, h, err, sizeof err));
    img.pixels[3 * (10 * w + 10)] = 7; /* one lit pixel at (10, 10) */
    uint8_t *over = calloc((size_t)w * h, 1);
    assert_non_null(over);
    for (int y = 40; y < 60; y++)
        for (int x = 120; x < 150; x++)
            over[(size_t)y * w + x] = 1;
    sl_view_cache c;
    sl_view_cache_init(&c);
    sl_view_key k;
    sl_view_key_init(&k);
    const sl_view_entry *e =
        sl_view_cache_drawable(&c, sl_view_cache_put(&c, &k, &img, NULL, NULL, NULL), over);
    assert_int_equal(e->n_parts, 2);
    assert_int_equal(e->parts[0].x, 10);
    assert_int_equal(e->parts[0].y, 10);
    assert_int_equal(e->parts[0].w * e->parts[0].h, 1);
    assert_int_equal(e->parts[1].x, 120);
    assert_int_equal(e->parts[1].y, 40);
    assert_int_equal(e->parts[1].w, 30);
    assert_int_equal(e->parts[1].h, 20);
    /* A second call keeps what the first made. */
    assert_ptr_equal(sl_view_cache_drawable(&c, e, NULL), e);
    assert_int_equal(e->n_parts, 2);
    free(over);
    sl_view_cache_free(&c);
}

/* An RGBA copy given with an image holds the coverage's rectangle only
 * (sl_reference_bufs): parts found by the scan are copied into it
 * again, so no byte it held before is drawn. */
static void a_given_copy_is_made_again_over_scanned_parts(void **state)
{
    (void)state;
    char err[256];
    const int w = 64, h = 48;
    sl_image img = {0};
    assert_true(sl_image_alloc(&img, w, h, err, sizeof err));
    for (int y = 10; y < 30; y++)
        for (int x = 5; x < 40; x++)
            img.pixels[3 * ((size_t)y * w + x) + (size_t)(x % 3)] = (uint8_t)(x + y);
    sl_image keep = copy_of(&img);
    uint8_t *over = calloc((size_t)w * h, 1), *rgba = malloc(4 * (size_t)w * h);
    assert_non_null(over);
    assert_non_null(rgba);
    memset(rgba, 0xA5, 4 * (size_t)w * h); /* an earlier picture's bytes */
    over[40 * w + 62] = 1; /* more than the scan's gap of columns away */
    sl_view_cache c;
    sl_view_cache_init(&c);
    sl_view_key k;
    sl_view_key_init(&k);
    const sl_view_entry *e =
        sl_view_cache_drawable(&c, sl_view_cache_put(&c, &k, &img, NULL, rgba, NULL), over);
    assert_int_equal(e->n_parts, 2);
    for (int i = 0; i < e->n_parts; i++) {
        const sl_view_part *q = &e->parts[i];
        for (int y = q->y; y < q->y + q->h; y++)
            for (int x = q->x; x < q->x + q->w; x++) {
                const uint8_t *p = keep.pixels + 3 * ((size_t)y * w + x),
                              *r = e->rgba + 4 * ((size_t)y * w + x);
                if (memcmp(r, p, 3) != 0 || r[3] != 255)
                    fail_msg("pixel (%d,%d) of part %d is %d,%d,%d,%d in the copy", x, y, i, r[0],
                             r[1], r[2], r[3]);
            }
    }
    sl_image_free(&keep);
    free(over);
    sl_view_cache_free(&c);
}

/* Error figures asked for a scene the reference refuses (a flattened
 * sphere) fail with their reason and give up no cached entry. */
static void a_refused_scene_keeps_the_cache(void **state)
{
    (void)state;
    char err[256];
    sl_headless *ctx = sl_headless_create(SIZE, SIZE, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    sl_frame f = view_frame(SL_VIEW_REFERENCE);
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        f.rot_y = 30.0f + 10.0f * (float)i;
        sl_image img = draw(r, &f, 0, 0, SIZE, SIZE);
        sl_image_free(&img);
    }
    const long n = computed(r, SL_VIEW_REFERENCE);
    assert_int_equal(n, SL_VIEW_CACHE_SLOTS);
    sl_frame g = view_frame(SL_VIEW_GEOMETRY);
    scene.scale[2] = 0.0f;
    sl_error_figures fig;
    const bool ok = sl_render_error_figures(r, &g, SIZE, SIZE, &fig, err, sizeof err);
    scene.scale[2] = 1.0f;
    assert_false(ok);
    for (int i = 0; i < SL_VIEW_CACHE_SLOTS; i++) {
        f.rot_y = 30.0f + 10.0f * (float)i;
        sl_image img = draw(r, &f, 0, 0, SIZE, SIZE);
        sl_image_free(&img);
    }
    assert_int_equal(computed(r, SL_VIEW_REFERENCE), n); /* all four still cached */
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

/* A reference entry is drawn in one part, its coverage's bounding
 * rectangle, which holds every pixel the reference lit (it writes only
 * the pixels it covers: the contract sl_view_cache_put relies on); for
 * the whole sphere, the cut-open one and a squashed one in perspective. */
static void a_reference_is_drawn_in_its_coverage_rectangle(void **state)
{
    (void)state;
    char err[256];
    const int w = 240, h = 180;
    for (int v = 0; v < 3; v++) {
        sl_scene s = scene;
        sl_camera cam = {SL_PROJ_ORTHO, 0.0f, 0.0f};
        if (v == 1)
            s.clip = true;
        if (v == 2) {
            s.scale[1] = 0.5f;
            cam.projection = SL_PROJ_PERSPECTIVE;
        }
        uint8_t *cov = malloc((size_t)w * h);
        assert_non_null(cov);
        sl_image img = {0};
        if (!sl_reference_image_rows(&s, &cam, 20.0, 30.0, w, h, NULL, true, &img, cov, err,
                                     sizeof err))
            fail_msg("%s", err);
        int x0 = w, x1 = -1, y0 = h, y1 = -1;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                size_t at = (size_t)y * w + x;
                const uint8_t *p = img.pixels + 3 * at;
                if ((p[0] | p[1] | p[2]) && !cov[at])
                    fail_msg("variant %d: pixel (%d,%d) is lit and not covered", v, x, y);
                if (cov[at]) {
                    x0 = x < x0 ? x : x0;
                    x1 = x > x1 ? x : x1;
                    y0 = y < y0 ? y : y0;
                    y1 = y > y1 ? y : y1;
                }
            }
        assert_true(x1 > x0 && y1 > y0);
        sl_image keep = copy_of(&img);
        sl_view_cache c;
        sl_view_cache_init(&c);
        sl_view_key k;
        sl_view_key_init(&k);
        const sl_view_entry *e =
            sl_view_cache_drawable(&c, sl_view_cache_put(&c, &k, &img, cov, NULL, NULL), NULL);
        assert_int_equal(e->n_parts, 1);
        assert_int_equal(e->parts[0].x, x0);
        assert_int_equal(e->parts[0].y, y0);
        assert_int_equal(e->parts[0].w, x1 - x0 + 1);
        assert_int_equal(e->parts[0].h, y1 - y0 + 1);
        assert_non_null(e->rgba);
        for (int y = y0; y <= y1; y++)
            for (int x = x0; x <= x1; x++) {
                const uint8_t *p = keep.pixels + 3 * ((size_t)y * w + x);
                const uint8_t *q = e->rgba + 4 * ((size_t)y * w + x);
                if (memcmp(q, p, 3) != 0 || q[3] != 255)
                    fail_msg("variant %d: pixel (%d,%d) is %d,%d,%d,%d in the RGBA copy, "
                             "expected %d,%d,%d,255", v, x, y, q[0], q[1], q[2], q[3], p[0], p[1],
                             p[2]);
            }
        sl_image_free(&keep);
        sl_view_cache_free(&c);
    }
}

/* The error view reads back only sl_pixel_view_coverable's rectangle of
 * the geometry frame: every solid, subdivision and polygon mode, faceted,
 * cut open, scaled, mirrored and in perspective covers no pixel outside
 * it. */
static void geometry_stays_in_the_coverable_rectangle(void **state)
{
    (void)state;
    char err[256];
    const int w = 150, h = 110;
    sl_headless *ctx = sl_headless_create(w, h, err, sizeof err);
    assert_non_null(ctx);
    sl_renderer *r = sl_renderer_create();
    uint8_t *cov = malloc((size_t)w * h), *ref_cov = malloc((size_t)w * h);
    assert_non_null(cov);
    assert_non_null(ref_cov);
    const sl_scene keep = scene;
    long checked = 0;
    for (int v = 0; v < 8; v++) {
        scene = keep;
        sl_frame f = view_frame(SL_VIEW_GEOMETRY);
        f.depth = v % 3;
        f.solid = (sl_solid)(v % SL_SOLID_COUNT);
        f.subdivision = v % 2 ? SL_SUBDIV_BISECT : SL_SUBDIV_PUSH;
        f.line = v % 2 == 0;
        f.faceted = v % 4 == 1;
        f.no_cull = v % 4 == 2;
        if (v == 3 || v == 6)
            scene.clip = true;
        if (v == 4 || v == 7) {
            scene.scale[0] = 1.4f;
            scene.scale[1] = v == 7 ? -0.7f : 0.7f;
        }
        if (v >= 5)
            f.camera = (sl_camera){SL_PROJ_PERSPECTIVE, 25.0f, -15.0f};
        assert_true(sl_render(r, &f, 0, 0, w, h, err, sizeof err));
        assert_true(sl_read_coverage_gl_rows(0, 0, w, h, cov, (size_t)w, err, sizeof err));
        sl_image ref = {0};
        assert_true(sl_reference_image_rows(&scene, &f.camera, f.rot_x, f.rot_y, w, h, NULL, true,
                                            &ref, ref_cov, err, sizeof err));
        sl_view_part q = sl_pixel_view_coverable(ref_cov, w, h);
        assert_true(q.w > 0 && q.h > 0);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                if (!cov[(size_t)y * w + x])
                    continue;
                checked++;
                if (x < q.x || x >= q.x + q.w || y < q.y || y >= q.y + q.h)
                    fail_msg("variant %d: pixel (%d,%d) covered outside %d,%d %dx%d", v, x, y,
                             q.x, q.y, q.w, q.h);
            }
        sl_image_free(&ref);
    }
    assert_true(checked > 8 * 500);
    scene = keep;
    free(cov);
    free(ref_cov);
    sl_renderer_destroy(r, true);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest pixel_views_tests[] = {
    cmocka_unit_test_setup(cached_frame_equals_a_fresh_one, setup),
    cmocka_unit_test_setup(a_rotation_computes_the_reference_once, setup),
    cmocka_unit_test_setup(each_key_field_invalidates, setup),
    cmocka_unit_test_setup(compare_cells_stay_cached, setup),
    cmocka_unit_test_setup(the_gizmo_is_not_measured, setup),
    cmocka_unit_test_setup(the_gizmo_grows_on_a_projector, setup),
    cmocka_unit_test(recycle_takes_the_replaced_entrys_buffers),
    cmocka_unit_test_setup(frames_on_recycled_buffers_are_fresh_frames, setup),
    cmocka_unit_test(parts_hold_every_lit_pixel),
    cmocka_unit_test(parts_hold_the_mask),
    cmocka_unit_test(a_given_copy_is_made_again_over_scanned_parts),
    cmocka_unit_test_setup(a_refused_scene_keeps_the_cache, setup),
    cmocka_unit_test_setup(a_reference_is_drawn_in_its_coverage_rectangle, setup),
    cmocka_unit_test_setup(geometry_stays_in_the_coverable_rectangle, setup),
};

SL_TEST_MAIN(pixel_views_tests)
