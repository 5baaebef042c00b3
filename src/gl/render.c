/*
 * render.c - the scene frame (see render.h): the frame's call list
 * (core/state/calls.h) built with the renderer's meshes and run
 * (calls_run.h), and the GL copies of the meshes it draws.
 */
#include "gl/render.h"

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gl/calls_run.h"
#include "gl/gl_mesh.h"

struct sl_renderer {
    sl_mesh_cache meshes;
    /* GL copies of the cached meshes: pure functions of (kind, depth), so
     * they stay valid when the CPU copy is evicted from the mesh cache;
     * the paths each holds, for the list's builder. */
    sl_gl_mesh gl[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    uint8_t compiled[SL_MESH_KIND_COUNT][SL_MESH_MAX_DEPTH + 1];
    sl_view_cache views;
    /* The adaptive mesh last drawn (one view's) and its GL copy. */
    sl_adaptive_slot adaptive;
    sl_gl_mesh adaptive_gl;
    /* The browser's flat triangles' colours (calls_run.h). */
    sl_face_colors flat_colors;
};

const double sl_render_adaptive_tols[SL_RENDER_ADAPTIVE_N_TOLS] = {
    64.0, 32.0, 16.0, 12.0, 8.0, 6.0, 4.0, 3.0, 2.0, 1.5, 1.0};

sl_renderer *sl_renderer_create(void)
{
    sl_renderer *r = calloc(1, sizeof *r);
    if (r) {
        sl_mesh_cache_init(&r->meshes);
        sl_view_cache_init(&r->views);
    }
    return r;
}

void sl_renderer_destroy(sl_renderer *r, bool gl_alive)
{
    if (!r)
        return;
    if (gl_alive) {
        for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
            for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
                sl_gl_mesh_release(&r->gl[k][d]);
        sl_gl_mesh_release(&r->adaptive_gl);
    }
    sl_adaptive_slot_free(&r->adaptive);
    free(r->flat_colors.rgba);
    sl_mesh_cache_free(&r->meshes);
    sl_view_cache_free(&r->views);
    free(r);
}

sl_mesh_cache *sl_renderer_meshes(sl_renderer *r)
{
    return &r->meshes;
}

sl_view_cache *sl_renderer_views(sl_renderer *r)
{
    return &r->views;
}

sl_draw_path sl_render_path_for(sl_draw_path path, uint64_t triangles)
{
    return sl_calls_path_for(path, triangles);
}

sl_draw_path sl_render_path(const sl_frame *f)
{
    return sl_calls_path(f);
}

bool sl_render_adaptive_picked(const sl_renderer *r, const sl_frame *f, int w, int h,
                               double *tolerance, double *interior_rmse)
{
    return sl_adaptive_picks_find(&r->adaptive.picks, f, w, h, tolerance, interior_rmse);
}

void sl_render_adaptive_keep(sl_renderer *r, const sl_frame *f, int w, int h, double tolerance,
                             double interior_rmse)
{
    sl_adaptive_picks_keep(&r->adaptive.picks, f, w, h, tolerance, interior_rmse);
}

void sl_render_adaptive_force(sl_renderer *r, double tolerance)
{
    r->adaptive.forced = tolerance > 0.0 ? tolerance : 0.0;
}

sl_adaptive_info sl_render_adaptive_info(const sl_renderer *r)
{
    return r->adaptive.info;
}

/* The frame's state-only list, run: with its clear, or without it
 * (over a frame just drawn at the viewport). */
static void begin(const sl_frame *f, int x, int y, int w, int h, bool clear)
{
    sl_calls c;
    char err[8];
    /* Without geometry nothing can fail: no mesh is fetched. */
    if (!sl_calls_build(&c, f, x, y, w, h, false, NULL, err, sizeof err))
        return;
    int n = 0;
    for (int i = 0; i < c.n; i++)
        if (clear || c.v[i].op != SL_CALL_CLEAR)
            c.v[n++] = c.v[i];
    c.n = n;
    sl_calls_run(&c, NULL);
}

void sl_render_begin(const sl_frame *f, int x, int y, int w, int h)
{
    begin(f, x, y, w, h, true);
}

void sl_render_begin_over(const sl_frame *f, int x, int y, int w, int h)
{
    begin(f, x, y, w, h, false);
}

void sl_render_end(void)
{
    sl_calls c;
    sl_calls_end(&c);
    sl_calls_run(&c, NULL);
}

/* The frame's call list with the renderer's meshes and lists: every
 * decision is made while the list is built; running it asks core
 * nothing. */
/* colors: the browser's flat triangles' colours (calls_run.h), which a
 * white mask does not use. */
static bool build_list(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, bool colors,
                       sl_calls *c, char *err, size_t errlen)
{
    sl_calls_env env = {&r->meshes, (const uint8_t(*)[SL_MESH_MAX_DEPTH + 1])r->compiled,
                        &r->adaptive, SL_RENDER_ADAPTIVE_DEFAULT_TOL,
                        SL_CALLS_FLAT_BY_PROVOKING_VERTEX && colors ? &r->flat_colors : NULL};
    return sl_calls_build(c, f, x, y, w, h, true, &env, err, errlen);
}

bool sl_render(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
               size_t errlen)
{
    if (f->view != SL_VIEW_GEOMETRY) {
        snprintf(err, errlen, "sl_render draws geometry frames: a per-pixel view goes through "
                              "sl_render_view");
        return false;
    }
    sl_calls c;
    if (!build_list(r, f, x, y, w, h, true, &c, err, errlen))
        return false;
    sl_calls_gl gl = {r->gl, r->compiled, &r->adaptive_gl};
    sl_calls_run(&c, &gl);
    return true;
}

/* The capabilities a flat white mask must have off, as GL names them
 * (the list's own enables of these are turned into disables). */
static const GLenum mask_off[] = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_TEXTURE_2D, GL_BLEND,
                                  GL_FOG, GL_DITHER, GL_ALPHA_TEST};
#define MASK_OFF_N (sizeof mask_off / sizeof mask_off[0])

bool sl_render_mask(sl_renderer *r, const sl_frame *f, int x, int y, int w, int h, char *err,
                    size_t errlen)
{
    if (f->view != SL_VIEW_GEOMETRY) {
        snprintf(err, errlen, "sl_render_mask draws geometry frames");
        return false;
    }
    sl_calls c;
    if (!build_list(r, f, x, y, w, h, false, &c, err, errlen))
        return false;
    if (c.draw.what == SL_GEOM_FAN) {
        /* It colours its own vertices, black among them: no mask (and no
         * reference, so no per-pixel view measures it). */
        snprintf(err, errlen, "the fan has no coverage mask");
        return false;
    }
    /* The frame's own list, so the geometry, transforms, depth test,
     * culling and clip planes are the picture's; only what would colour a
     * fragment changes: no lighting or colour material (an unlit fragment
     * takes the current colour, white), a black clear. */
    for (int i = 0; i < c.n; i++) {
        sl_call *k = &c.v[i];
        if (k->op == SL_CALL_ENABLE &&
            (k->e[0] == SL_GL_LIGHTING || k->e[0] == SL_GL_COLOR_MATERIAL ||
             k->e[0] == SL_GL_BLEND || k->e[0] == SL_GL_TEXTURE_2D))
            k->op = SL_CALL_DISABLE;
        else if (k->op == SL_CALL_COLOR4FV)
            k->f[0] = k->f[1] = k->f[2] = k->f[3] = 1.0f;
        else if (k->op == SL_CALL_CLEAR_COLOR)
            k->f[0] = k->f[1] = k->f[2] = k->f[3] = 0.0f;
    }
    GLboolean was[MASK_OFF_N];
    GLfloat colour[4];
    glGetFloatv(GL_CURRENT_COLOR, colour);
    for (size_t i = 0; i < MASK_OFF_N; i++) {
        was[i] = glIsEnabled(mask_off[i]);
        glDisable(mask_off[i]);
    }
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    sl_calls_gl gl = {r->gl, r->compiled, &r->adaptive_gl};
    sl_calls_run(&c, &gl);
    /* As the picture's frame found them: it sets what it uses, but the
     * lab's other drawing (text, the HUD) relies on GL's defaults. */
    for (size_t i = 0; i < MASK_OFF_N; i++) {
        if (was[i])
            glEnable(mask_off[i]);
        else
            glDisable(mask_off[i]);
    }
    glColor4fv(colour);
    return true;
}
