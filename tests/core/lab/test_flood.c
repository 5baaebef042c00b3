/*
 * test_flood.c - floods and long sessions: 10 000 random keys
 * through the pure key handler, with a fixed seed so that a failure names
 * the key index that broke it and replays exactly.
 *
 * After every key the state must be in range (mode, depth in [0, max],
 * angles in [0, 360), a scene GL would accept), and the mesh the window
 * would draw is fetched from a mesh cache, as the renderer does: under the
 * cache's stated limit no mesh is ever built twice, and the cache's bytes
 * stay within the limit.  A second test shrinks the limit so that eviction
 * runs and checks that memory stays bounded anyway.
 */
#include <stdint.h>
#include <stdlib.h>

#include "sl_test.h"

#include "core/lab/lab.h"
#include "core/geom/mesh.h"
#include "core/geom/mesh_cache.h"
#include "core/scene/scene.h"

#define FLOOD_KEYS 10000

/* A small LCG of our own (Knuth's MMIX constants): rand() differs
 * between C libraries, and the sequence must be the same everywhere. */
static uint32_t next_rand(uint64_t *s)
{
    *s = *s * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(*s >> 33);
}

/* Half the keys from those the handler knows (so deep states are
 * reached), half anything at all, including codes no key has. */
static int random_key(uint64_t *s)
{
    static const int known[] = {'1', '2', '3', '4', '5', 'm', '+', '=', '-', 'p', 'r', 'h', 'c',
                                's', 'q', SL_KEY_ESC, SL_KEY_LEFT, SL_KEY_RIGHT, SL_KEY_UP,
                                SL_KEY_DOWN, SL_KEY_SHIFT_LEFT, SL_KEY_SHIFT_RIGHT,
                                SL_KEY_SHIFT_UP, SL_KEY_SHIFT_DOWN, '+', '+', '+'};
    uint32_t r = next_rand(s);
    if (r & 1)
        return known[(r >> 1) % (sizeof known / sizeof known[0])];
    return (int)((r >> 1) % 600) - 44; /* -44 .. 555 */
}

static void check_state(const sl_lab *lab, int i)
{
    char err[256];
    if (!(lab->s.mode >= 0 && lab->s.mode < SL_MODE_COUNT))
        fail_msg("key %d: mode %d out of range", i, (int)lab->s.mode);
    if (!(lab->s.depth >= 0 && lab->s.depth <= lab->max_depth))
        fail_msg("key %d: depth %d outside [0, %d]", i, lab->s.depth, lab->max_depth);
    if (lab->max_depth != SL_LAB_MAX_DEPTH)
        fail_msg("key %d: max_depth changed to %d", i, lab->max_depth);
    if (!(lab->s.rot_x >= 0.0f && lab->s.rot_x < 360.0f) || !(lab->s.rot_y >= 0.0f && lab->s.rot_y < 360.0f))
        fail_msg("key %d: rotation %g,%g outside [0, 360)", i, (double)lab->s.rot_x, (double)lab->s.rot_y);
    if (!sl_scene_validate(&lab->s.scene, err, sizeof err))
        fail_msg("key %d: scene no longer valid: %s", i, err);
}

/* The mesh a mode draws, as render.c's sl_frame_for picks it; the views
 * without geometry of their own fetch nothing. */
static bool mesh_for(const sl_lab *lab, sl_mesh_kind *kind, int *depth)
{
    switch (lab->s.mode) {
    case SL_MODE_FLAT:
        *kind = SL_MESH_FACETED;
        *depth = 0;
        return true;
    case SL_MODE_INTERPOLATE:
        *kind = SL_MESH_SMOOTH;
        *depth = 0;
        return true;
    case SL_MODE_SUBDIVIDE:
        *kind = SL_MESH_SMOOTH;
        *depth = lab->s.depth;
        return true;
    default:
        return false;
    }
}

static size_t max_mesh_bytes(void)
{
    /* The largest mesh the keys can reach plus the smooth mesh a faceted
     * one is derived from: what the cache may hold beyond its limit
     * while it keeps the mesh just asked for. */
    size_t v = (size_t)sl_icosphere_vertices(SL_LAB_MAX_DEPTH);
    size_t t = (size_t)sl_icosphere_triangles(SL_LAB_MAX_DEPTH);
    return v * 3 * sizeof(float) + t * 3 * sizeof(uint32_t) + 9 * t * 2 * sizeof(float);
}

static void run_flood(sl_mesh_cache *mc, uint64_t seed, unsigned *fetches, int *deepest)
{
    sl_lab lab;
    sl_lab_init(&lab);
    uint64_t s = seed;
    char err[256];
    *fetches = 0;
    *deepest = 0;
    for (int i = 0; i < FLOOD_KEYS; i++) {
        int key = random_key(&s);
        sl_action a = sl_lab_key(&lab, key);
        (void)a;
        check_state(&lab, i);
        sl_mesh_kind kind;
        int depth;
        if (!mesh_for(&lab, &kind, &depth))
            continue;
        if (!sl_mesh_cache_get(mc, kind, depth, NULL, err, sizeof err))
            fail_msg("key %d: mesh (%d, %d) not built: %s", i, (int)kind, depth, err);
        (*fetches)++;
        if (depth > *deepest)
            *deepest = depth;
        if (mc->bytes > mc->limit && mc->bytes > max_mesh_bytes())
            fail_msg("key %d: cache holds %zu bytes, limit %zu", i, mc->bytes, mc->limit);
    }
}

static void flood_keeps_state_in_range_and_builds_once(void **state)
{
    (void)state;
    sl_mesh_cache mc;
    sl_mesh_cache_init(&mc);
    unsigned fetches;
    int deepest;
    run_flood(&mc, 20261213u, &fetches, &deepest);
    unsigned built = 0;
    for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
        for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++) {
            if (mc.builds[k][d] > 1)
                fail_msg("mesh (kind %d, depth %d) built %u times under the limit", k, d,
                         mc.builds[k][d]);
            built += mc.builds[k][d];
        }
    print_message("%d keys, %u mesh fetches, %u builds, deepest %d, %zu bytes cached\n",
                  FLOOD_KEYS, fetches, built, deepest, mc.bytes);
    /* The flood must have reached deep states, or it proved little. */
    assert_true(deepest >= 6);
    assert_true(fetches > FLOOD_KEYS / 4);
    assert_true(mc.bytes <= mc.limit);
    sl_mesh_cache_free(&mc);
    assert_int_equal(mc.bytes, 0);
}

static void flood_under_a_small_limit_stays_bounded(void **state)
{
    (void)state;
    sl_mesh_cache mc;
    sl_mesh_cache_init(&mc);
    /* Far below depth 8's 24 MB: every deep visit evicts. */
    mc.limit = (size_t)1 << 20;
    unsigned fetches;
    int deepest;
    run_flood(&mc, 7u, &fetches, &deepest);
    unsigned rebuilt = 0;
    for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
        for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
            rebuilt += mc.builds[k][d] > 1;
    print_message("small limit: %u fetches, %u meshes rebuilt after eviction, %zu bytes cached\n",
                  fetches, rebuilt, mc.bytes);
    /* Eviction really ran (meshes came back), and the bound held. */
    assert_true(rebuilt > 0);
    assert_true(mc.bytes <= max_mesh_bytes());
    sl_mesh_cache_free(&mc);
}

static void same_seed_same_session(void **state)
{
    (void)state;
    uint64_t a = 99, b = 99;
    sl_lab la, lb;
    sl_lab_init(&la);
    sl_lab_init(&lb);
    for (int i = 0; i < 2000; i++) {
        sl_lab_key(&la, random_key(&a));
        sl_lab_key(&lb, random_key(&b));
    }
    assert_memory_equal(&la, &lb, sizeof la);
}

static const struct CMUnitTest flood_tests[] = {
    cmocka_unit_test(flood_keeps_state_in_range_and_builds_once),
    cmocka_unit_test(flood_under_a_small_limit_stays_bounded),
    cmocka_unit_test(same_seed_same_session),
};

SL_TEST_MAIN(flood_tests)
