/*
 * test_reference_fast.c - the fast reference image (hoisted per frame,
 * over the disc's span, over a row pool) against the plain one, every
 * pixel through sl_reference_vertex_color, byte for byte and coverage
 * alike; the same bytes on any number of threads and in either row
 * order; the row pool runs every row exactly once.
 */
#include <math.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "sl_test.h"
#include "core/light/reference.h"
#include "core/light/row_pool.h"
#include "core/scene/scene.h"

/* The variants a scene is tried in: every path of the fast image (clip,
 * two-sided back faces, a mirroring and a non-uniform scale under each
 * normalization, local viewer, colour material, lighting off, shininess
 * 0, 1 and 128 and one below GL's range, spot exponents 0 and 1, a
 * positional attenuated light in the model frame). */
#define VARIANTS 14

static void variant(sl_scene *s, int var)
{
    switch (var) {
    case 1: s->clip = true; s->two_side = true; break;
    case 2: s->scale[0] = 1.3f; s->scale[1] = 0.7f; s->scale[2] = 0.9f; break;
    case 3:
        s->scale[0] = s->scale[1] = s->scale[2] = 0.6f;
        s->normalize = SL_NORMALIZE_RESCALE;
        break;
    case 4:
        s->scale[0] = 1.2f;
        s->scale[1] = 0.8f;
        s->scale[2] = -1.0f;
        s->normalize = SL_NORMALIZE_ON;
        s->two_side = true;
        break;
    case 5: s->local_viewer = true; break;
    case 6:
        s->color_material = SL_CM_AMBIENT_AND_DIFFUSE;
        s->color[0] = 0.3f;
        s->color[1] = 0.9f;
        s->color[2] = 0.2f;
        break;
    case 7: s->lighting = false; break;
    case 8: s->material.shininess = 0.0f; break;
    case 9:
        s->material.shininess = 1.0f;
        s->lights[0].spot_cutoff = 30.0f;
        s->lights[0].spot_exponent = 1.0f;
        break;
    case 10:
        s->lights[0].spot_cutoff = 60.0f;
        s->lights[0].spot_exponent = 0.0f;
        s->local_viewer = true;
        s->clip = true;
        break;
    case 12: s->material.shininess = 128.0f; break; /* GL's largest */
    case 13:
        /* Outside GL's range, where no scene file can go (they are
         * refused): the fast image still follows pow. */
        s->material.shininess = -2.5f;
        break;
    case 11:
        s->lights[1] = s->lights[0];
        s->lights[1].enabled = true;
        s->lights[1].position[0] = 2.0f;
        s->lights[1].position[3] = 1.0f;
        s->lights[1].attenuation[1] = 0.3f;
        s->lights[1].frame = SL_LIGHT_FRAME_MODEL;
        break;
    default: break;
    }
}

/* Image and coverage of a w x h picture; fast or plain. */
typedef struct picture {
    sl_image img;
    uint8_t *cov;
} picture;

static picture fast_picture(const sl_scene *s, const sl_camera *c, double rx, double ry, int w,
                            int h, sl_row_pool *pool, bool bottom_up)
{
    picture p;
    char err[256];
    p.cov = malloc((size_t)w * (size_t)h);
    assert_non_null(p.cov);
    if (!sl_reference_image_rows(s, c, rx, ry, w, h, pool, bottom_up, &p.img, p.cov, err,
                                 sizeof err))
        fail_msg("%s", err);
    return p;
}

static picture plain_picture(const sl_scene *s, const sl_camera *c, double rx, double ry, int w,
                             int h)
{
    picture p;
    char err[256];
    p.cov = malloc((size_t)w * (size_t)h);
    assert_non_null(p.cov);
    if (!sl_reference_image_plain(s, c, rx, ry, w, h, &p.img, p.cov, err, sizeof err))
        fail_msg("%s", err);
    return p;
}

static void picture_free(picture *p)
{
    sl_image_free(&p->img);
    free(p->cov);
}

/* Pixels (image bytes or coverage) where a and b differ. */
static long differing(const picture *a, const picture *b)
{
    long n = 0;
    const size_t px = (size_t)a->img.width * (size_t)a->img.height;
    for (size_t i = 0; i < px; i++)
        n += memcmp(a->img.pixels + 3 * i, b->img.pixels + 3 * i, 3) != 0 || a->cov[i] != b->cov[i];
    return n;
}

/* Reverses the rows of a picture in place. */
static void flip(picture *p)
{
    const int w = p->img.width, h = p->img.height;
    sl_image_flip_rows(&p->img);
    for (int top = 0, bottom = h - 1; top < bottom; top++, bottom--)
        for (int x = 0; x < w; x++) {
            uint8_t t = p->cov[(size_t)top * w + x];
            p->cov[(size_t)top * w + x] = p->cov[(size_t)bottom * w + x];
            p->cov[(size_t)bottom * w + x] = t;
        }
}

static void fast_image_is_the_plain_image(void **state)
{
    (void)state;
    static const int sizes[][2] = {{64, 64}, {97, 61}, {48, 130}};
    long cases = 0, lit = 0;
    for (int pi = 0; pi < sl_scene_preset_count(); pi++)
        for (int var = 0; var < VARIANTS; var++)
            for (int cam = 0; cam < 3; cam++) {
                sl_scene s;
                assert_true(sl_scene_preset(sl_scene_preset_name(pi), &s));
                if (!sl_reference_supports(&s))
                    continue;
                variant(&s, var);
                sl_camera c = {cam == 1 ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO,
                               cam ? 25.0f : 0.0f, cam ? -40.0f : 0.0f};
                for (int si = 0; si < 3; si++) {
                    int w = sizes[si][0], h = sizes[si][1];
                    double rx = 11.0 + 37.0 * (var + si), ry = 23.0 + 53.0 * (cam + si);
                    picture a = fast_picture(&s, &c, rx, ry, w, h, NULL, false);
                    picture b = plain_picture(&s, &c, rx, ry, w, h);
                    long d = differing(&a, &b);
                    if (d)
                        fail_msg("%s variant %d camera %d %dx%d: %ld pixels differ",
                                 sl_scene_preset_name(pi), var, cam, w, h, d);
                    for (size_t i = 0; i < (size_t)w * (size_t)h; i++)
                        lit += b.cov[i] != 0;
                    cases++;
                    picture_free(&a);
                    picture_free(&b);
                }
            }
    /* Every preset with a sphere was tried, and the discs were there. */
    assert_true(cases > 500);
    assert_true(lit > cases * 500);
}

/* A row whose pixel centres pass exactly through the sphere's top (y = 1
 * in the sphere's frame, here after the cut-open sphere's camera turn):
 * the row's own discriminant is rounding below 0 there (-4.5e-13) while
 * one pixel's is above it (2.8e-14), and the plain image covers that
 * pixel.  The fast image once dropped the row (found by a fuzzer of fast
 * against plain). */
static void the_row_that_grazes_the_sphere_keeps_its_pixel(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    s.clip = true;
    s.two_side = true;
    const sl_camera c = {SL_PROJ_ORTHO, 0x1.0d08aap+8f, 0x1.e36388p+7f};
    const double rx = 117.31228806363498, ry = 69.968113587666693;
    picture a = fast_picture(&s, &c, rx, ry, 105, 57, NULL, false);
    picture b = plain_picture(&s, &c, rx, ry, 105, 57);
    /* The plain image covers the grazing pixel: the case is still here. */
    assert_int_equal(b.cov[9 * 105 + 52], 1);
    assert_int_equal(differing(&a, &b), 0);
    picture_free(&a);
    picture_free(&b);
}

/* Random scenes, far outside the presets: one to four lights in any
 * frame, some spots, colours in [0, 1.2], signed, huge, denormal, 0 or
 * not finite, every normalization, scales that mirror or squash, clip
 * and two-sided, either projection, any camera and rotation, sizes 40 to
 * 129; shininess anywhere in (0, 128].  xorshift64 from a fixed seed, so
 * a failure names a scene that comes back.  The grazing row above was
 * found this way. */
static uint64_t rng_next(uint64_t *st)
{
    *st ^= *st << 13;
    *st ^= *st >> 7;
    *st ^= *st << 17;
    return *st;
}

static double rng_unit(uint64_t *st)
{
    return (double)(rng_next(st) >> 11) * 0x1p-53;
}

static float rng_colour(uint64_t *st)
{
    const int kind = (int)(rng_next(st) % 20);
    if (kind < 10)
        return (float)(rng_unit(st) * 1.2);
    if (kind < 14)
        return (float)(rng_unit(st) * 4.0 - 2.0);
    if (kind == 14)
        return (float)ldexp(rng_unit(st), (int)(rng_next(st) % 120)) * (rng_next(st) & 1 ? 1.0f : -1.0f);
    if (kind == 15)
        return 0.0f;
    if (kind == 16)
        return ldexpf(1.0f, -(int)(rng_next(st) % 149)); /* down to the least denormal */
    if (kind == 17)
        return rng_next(st) % 8 == 0 ? NAN : rng_next(st) & 1 ? INFINITY : -INFINITY;
    return (float)(rng_next(st) % 256) / 255.0f;
}

static void random_scene(uint64_t *st, sl_scene *s, sl_camera *c, double *rx, double *ry, int *w,
                         int *h)
{
    sl_scene_gl_defaults(s);
    s->lighting = true;
    const int n = 1 + (int)(rng_next(st) % 4);
    for (int i = 0; i < n; i++) {
        sl_light *l = &s->lights[rng_next(st) % SL_MAX_LIGHTS];
        l->enabled = true;
        for (int k = 0; k < 4; k++) {
            l->ambient[k] = rng_colour(st);
            l->diffuse[k] = rng_colour(st);
            l->specular[k] = rng_colour(st);
        }
        l->position[0] = (float)(rng_unit(st) * 4.0 - 2.0);
        l->position[1] = (float)(rng_unit(st) * 4.0 - 2.0);
        l->position[2] = (float)(rng_unit(st) * 4.0 - 1.0);
        l->position[3] = 0.0f;
        l->frame = (sl_light_frame)(rng_next(st) % 3);
        if (rng_next(st) % 4 == 0) {
            l->spot_cutoff = (float)(rng_unit(st) * 90.0);
            l->spot_exponent = (float)(rng_unit(st) * 128.0);
            for (int k = 0; k < 3; k++)
                l->spot_direction[k] = (float)(rng_unit(st) * 2.0 - 1.0);
        }
    }
    for (int k = 0; k < 4; k++) {
        s->material.ambient[k] = rng_colour(st);
        s->material.diffuse[k] = rng_colour(st);
        s->material.specular[k] = rng_colour(st);
        s->material.emission[k] = rng_next(st) & 1 ? 0.0f : rng_colour(st);
        s->model_ambient[k] = rng_colour(st);
        s->color[k] = rng_colour(st);
    }
    const double shininess = rng_unit(st) * 128.0;
    s->material.shininess = shininess > 0.0 ? (float)shininess : 128.0f;
    s->color_material = rng_next(st) % 3 == 0 ? (sl_color_material)(rng_next(st) % 6) : SL_CM_OFF;
    s->two_side = rng_next(st) & 1;
    s->clip = rng_next(st) % 3 == 0;
    s->normalize = (sl_normalize_mode)(rng_next(st) % 3);
    const int scaling = (int)(rng_next(st) % 4);
    for (int k = 0; k < 3; k++) {
        float v = scaling == 0 ? 1.0f : (float)(0.4 + rng_unit(st) * 1.2);
        s->scale[k] = rng_next(st) % 6 == 0 ? -v : v;
    }
    c->projection = rng_next(st) & 1 ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
    c->yaw = (float)(rng_unit(st) * 360.0);
    c->pitch = (float)(rng_unit(st) * 360.0);
    *rx = rng_unit(st) * 360.0;
    *ry = rng_unit(st) * 360.0;
    *w = 40 + (int)(rng_next(st) % 90);
    *h = 40 + (int)(rng_next(st) % 90);
}

static void random_scenes_are_the_plain_image(void **state)
{
    (void)state;
    uint64_t st = 0x9e3779b97f4a7c15ull;
    long tried = 0;
    for (int i = 0; i < 1500; i++) {
        const uint64_t at = st;
        sl_scene s;
        sl_camera c;
        double rx, ry;
        int w, h;
        random_scene(&st, &s, &c, &rx, &ry, &w, &h);
        if (!sl_reference_supports(&s))
            continue;
        picture a = fast_picture(&s, &c, rx, ry, w, h, NULL, false);
        picture b = plain_picture(&s, &c, rx, ry, w, h);
        long d = differing(&a, &b);
        if (d)
            fail_msg("random scene %d (state 0x%016llx): %ld pixels differ", i,
                     (unsigned long long)at, d);
        picture_free(&a);
        picture_free(&b);
        tried++;
    }
    /* Most random scenes have a reference. */
    assert_true(tried > 1000);
}

/* The comparison above sees a change of a few levels: a scene
 * whose light is 3/255 redder differs over much of the disc. */
static void fast_comparison_can_fail(void **state)
{
    (void)state;
    sl_scene s, t;
    assert_true(sl_scene_preset("highlight", &s));
    t = s;
    t.lights[0].diffuse[0] += 3.0f / 255.0f;
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    picture a = fast_picture(&t, &home, 20, 30, 64, 64, NULL, false);
    picture b = plain_picture(&s, &home, 20, 30, 64, 64);
    assert_true(differing(&a, &b) > 100);
    picture_free(&a);
    picture_free(&b);
}

static void threads_give_the_same_image(void **state)
{
    (void)state;
    static const char *const scenes[] = {"lecture", "highlight", "spot"};
    const sl_camera cams[2] = {{SL_PROJ_ORTHO, 0.0f, 0.0f}, {SL_PROJ_PERSPECTIVE, 30.0f, 15.0f}};
    for (size_t si = 0; si < sizeof scenes / sizeof scenes[0]; si++) {
        sl_scene s;
        if (!sl_scene_preset(scenes[si], &s))
            fail_msg("no preset %s", scenes[si]);
        for (int ci = 0; ci < 2; ci++) {
            picture one = fast_picture(&s, &cams[ci], 31, 47, 211, 157, NULL, false);
            for (int n = 1; n <= 5; n++) {
                sl_row_pool *pool = sl_row_pool_create(n);
                assert_non_null(pool);
                assert_int_equal(sl_row_pool_threads(pool), n);
                for (int bu = 0; bu < 2; bu++) {
                    picture many = fast_picture(&s, &cams[ci], 31, 47, 211, 157, pool, bu);
                    if (bu)
                        flip(&many);
                    assert_int_equal(differing(&one, &many), 0);
                    picture_free(&many);
                }
                sl_row_pool_destroy(pool);
            }
            picture_free(&one);
        }
    }
}

/* Buffers of an earlier picture handed back to sl_reference_image_into
 * (the view cache recycles them): filled with a pattern first, the
 * image and coverage come out the plain ones in every byte, and the RGBA
 * copy the image with alpha 255 across the coverage's bounding
 * rectangle (the part drawn), on the fast paths (vector
 * lights, positional lights, lighting off) and the plain one (a back
 * material of its own, lit two-sided), threaded, in either row order. */
static void reused_buffers_are_rewritten(void **state)
{
    (void)state;
    enum { W = 113, H = 87 };
    static uint8_t rgb[3 * W * H], cov[W * H], rgba[4 * W * H];
    static const char *const scenes[] = {"lecture", "highlight", "spot", "two-lights"};
    sl_row_pool *pool = sl_row_pool_create(3);
    assert_non_null(pool);
    long checked = 0;
    for (size_t si = 0; si < sizeof scenes / sizeof scenes[0]; si++)
        for (int var = 0; var < 4; var++) {
            sl_scene s;
            if (!sl_scene_preset(scenes[si], &s))
                fail_msg("no preset %s", scenes[si]);
            if (var == 1)
                s.lighting = false;
            if (var == 2)
                s.local_viewer = true;
            if (var == 3) {
                s.two_side = true;
                s.back_own = true;
                s.clip = true;
                s.back = s.material;
                s.back.diffuse[0] = 0.9f;
            }
            const sl_camera c = {SL_PROJ_ORTHO, 0.0f, 0.0f};
            picture want = plain_picture(&s, &c, 17.0, 41.0, W, H);
            for (int bu = 0; bu < 2; bu++) {
                memset(rgb, 0xA5, sizeof rgb);
                memset(cov, 0xA5, sizeof cov);
                memset(rgba, 0xA5, sizeof rgba);
                const sl_reference_bufs b = {rgb, cov, rgba};
                char err[256];
                if (!sl_reference_image_into(&s, &c, 17.0, 41.0, W, H, pool, bu, &b, err,
                                             sizeof err))
                    fail_msg("%s", err);
                /* The image and coverage everywhere; the RGBA copy in the
                 * coverage's bounding rectangle, the part the view draws. */
                int x0 = W, x1 = -1, y0 = H, y1 = -1;
                for (int y = 0; y < H; y++)
                    for (int x = 0; x < W; x++) {
                        const size_t at = (size_t)y * W + (size_t)x,
                                     from = (size_t)(bu ? H - 1 - y : y) * W + (size_t)x;
                        if (memcmp(rgb + 3 * at, want.img.pixels + 3 * from, 3) != 0 ||
                            cov[at] != want.cov[from])
                            fail_msg("%s variant %d rows %s: pixel %d,%d not rewritten", scenes[si],
                                     var, bu ? "bottom-up" : "top-first", x, y);
                        if (cov[at]) {
                            x0 = x < x0 ? x : x0;
                            x1 = x > x1 ? x : x1;
                            y0 = y < y0 ? y : y0;
                            y1 = y > y1 ? y : y1;
                        }
                        checked += want.cov[from];
                    }
                for (int y = y0; y <= y1; y++)
                    for (int x = x0; x <= x1; x++) {
                        const size_t at = (size_t)y * W + (size_t)x;
                        if (memcmp(rgba + 4 * at, rgb + 3 * at, 3) != 0 || rgba[4 * at + 3] != 255)
                            fail_msg("%s variant %d rows %s: RGBA pixel %d,%d not rewritten",
                                     scenes[si], var, bu ? "bottom-up" : "top-first", x, y);
                    }
            }
            picture_free(&want);
        }
    sl_row_pool_destroy(pool);
    /* The discs (some 2600 pixels each) were there to compare. */
    assert_true(checked > 16 * 2 * 2000);
}

typedef struct row_count {
    atomic_int *hits;
} row_count;

static void count_rows(void *ctx, int row0, int row1)
{
    row_count *c = ctx;
    for (int r = row0; r < row1; r++)
        atomic_fetch_add(&c->hits[r], 1);
}

static void pool_runs_every_row_once(void **state)
{
    (void)state;
    static const int rows[] = {0, 1, 7, 8, 9, 63, 64, 65, 1000};
    atomic_int hits[1000];
    row_count c = {hits};
    for (int n = 1; n <= 4; n++) {
        sl_row_pool *pool = sl_row_pool_create(n);
        assert_non_null(pool);
        for (int job = 0; job < 20; job++) /* the same pool, job after job */
            for (size_t ri = 0; ri < sizeof rows / sizeof rows[0]; ri++) {
                for (int r = 0; r < 1000; r++)
                    atomic_init(&hits[r], 0);
                sl_row_pool_run(pool, rows[ri], count_rows, &c);
                for (int r = 0; r < 1000; r++)
                    assert_int_equal(atomic_load(&hits[r]), r < rows[ri] ? 1 : 0);
            }
        sl_row_pool_destroy(pool);
    }
    /* No pool: the caller's thread, the same rows. */
    for (int r = 0; r < 1000; r++)
        atomic_init(&hits[r], 0);
    sl_row_pool_run(NULL, 37, count_rows, &c);
    for (int r = 0; r < 1000; r++)
        assert_int_equal(atomic_load(&hits[r]), r < 37 ? 1 : 0);
}

static const struct CMUnitTest tests[] = {
    cmocka_unit_test(fast_image_is_the_plain_image),
    cmocka_unit_test(the_row_that_grazes_the_sphere_keeps_its_pixel),
    cmocka_unit_test(random_scenes_are_the_plain_image),
    cmocka_unit_test(fast_comparison_can_fail),
    cmocka_unit_test(threads_give_the_same_image),
    cmocka_unit_test(reused_buffers_are_rewritten),
    cmocka_unit_test(pool_runs_every_row_once),
};

SL_TEST_MAIN(tests)
