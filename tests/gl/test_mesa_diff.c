/*
 * test_mesa_diff.c - differential test: random scenes, Mesa's per-vertex
 * colours against the reference's.
 *
 * Each scene sets every parameter of the lighting over its whole GL range
 * (1 to 8 lights; directional, point and spot lights, directional spots
 * included; cutoff at and near its edges 0, 0.5, 89.5, 90, and 180;
 * exponent and shininess at 0 and 128 and between; all three attenuation
 * coefficients; local viewer; two-sided lighting, with and without a back
 * material of its own (GL_BACK); every colour material mode; emission;
 * GL_NORMALIZE and GL_RESCALE_NORMAL under uniform, non-uniform and
 * mirroring scales; lighting off) and draws 32 random
 * triangles through the lab's renderer (sl_render_mesh: its own GL state
 * for lights, material and normals), in feedback mode, so every vertex's
 * colour comes back as a float.  The reference evaluates each vertex from
 * the same float inputs; they must agree to 1 level of 255 in every
 * channel, alpha included.
 *
 * The reference follows the specification; where Mesa departs from it
 * (reference.h's SL_DEPARTURE_*), the comparison is against the
 * reference with the departure evaluated the driver's way, so the rest of
 * such a scene is still checked, and every vertex where the departure
 * shows is counted and must belong to a scene that sl_reference_departures
 * names.  Vertices on a discontinuity of the equation (n.l = 0 under a
 * specular, a cone's edge), where float and double may take different
 * sides, are skipped and counted.
 *
 *   SL_DIFF_SCENES  how many scenes (ctest: 300; docs/accuracy.md runs 10 000)
 *   SL_DIFF_SEED    the seed (any 64-bit number, decimal or 0x hex)
 *   SL_DIFF_FIRST   the index of the first scene (to rerun one failure)
 *   SL_DIFF_PATH    one draw path for every scene (immediate, dlist, arrays,
 *                   vbo) instead of a random one
 *
 * A failing scene prints the seed, its index and the command that reruns
 * it alone, and writes a scene file (src/core/scene/scene.h's format)
 * with the rotation and the failing vertex in its comments.
 *
 * Over 500 lines: the random scene generator and the comparison belong
 * together (the generator's ranges are what is tested).
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "mesa_probe.h"
#include "sl_test.h"
#include "platform/headless.h"
#include "core/light/reference.h"
#include "gl/render.h"
#include "core/scene/scene.h"
#include "core/formats/state_file.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The viewport: square, so the view volume is |x|, |y| <= 1.5, |z| <= 10. */
#define VIEW 64
#define TRIANGLES 32
#define DEFAULT_SCENES 300
#define DEFAULT_SEED 0x5eed14d1ffULL
/* Scenes that share one structure (one Mesa vertex program) and differ in
 * every value: 10 cuts the compiling to a tenth. */
#define SCENES_PER_SHAPE 10

/* --- the generator: splitmix64 seeds, xorshift64* draws --------------- */

typedef struct rng {
    uint64_t s;
} rng;

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* Scene i of a seed has a generator of its own, so any scene can be
 * drawn again alone. */
static rng rng_for(uint64_t seed, uint64_t index)
{
    uint64_t x = seed ^ (index * 0xd1342543de82ef95ULL);
    rng r = {splitmix64(&x)};
    if (r.s == 0)
        r.s = 1; /* xorshift's one forbidden state */
    return r;
}

static uint64_t next_u64(rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 0x2545f4914f6cdd1dULL;
}

/* Uniform in [0, 1), 53 bits. */
static double uniform(rng *r)
{
    return (double)(next_u64(r) >> 11) * 0x1.0p-53;
}

static double range(rng *r, double lo, double hi)
{
    return lo + (hi - lo) * uniform(r);
}

static int pick(rng *r, int n)
{
    return (int)(uniform(r) * n);
}

static bool chance(rng *r, double p)
{
    return uniform(r) < p;
}

/* log-uniform in [lo, hi] (both > 0). */
static double log_range(rng *r, double lo, double hi)
{
    return exp(range(r, log(lo), log(hi)));
}

static void unit_vector(rng *r, double v[3])
{
    /* Uniform on the sphere: z uniform in [-1, 1], angle uniform. */
    double z = range(r, -1.0, 1.0), a = range(r, 0.0, 2.0 * M_PI), s = sqrt(1.0 - z * z);
    v[0] = s * cos(a);
    v[1] = s * sin(a);
    v[2] = z;
}

/* A colour component: mostly in [0, 1]; GL takes any value, so now and
 * then a negative one or one above 1 (clamping happens once, at the end). */
static float colour(rng *r)
{
    if (chance(r, 0.1))
        return (float)range(r, -0.5, 1.5);
    if (chance(r, 0.1))
        return chance(r, 0.5) ? 0.0f : 1.0f;
    return (float)uniform(r);
}

static void rgba(rng *r, float c[4])
{
    for (int k = 0; k < 3; k++)
        c[k] = colour(r);
    c[3] = (float)uniform(r);
}

/* A cutoff inside (0, 90): the edges and their neighbours half the time. */
static float cutoff(rng *r)
{
    static const float edges[] = {0.0f, 0.5f, 89.5f, 90.0f};
    if (chance(r, 0.5))
        return edges[pick(r, 4)];
    return (float)range(r, 0.0, 90.0);
}

/* An exponent in (0, 128]: 128 a third of the time. */
static float exponent(rng *r)
{
    return chance(r, 0.33) ? 128.0f : (float)range(r, 0.0, 128.0);
}

static float attenuation_factor(rng *r)
{
    switch (pick(r, 6)) {
    case 0:
    case 1: return 0.0f;
    case 2: return 1e-3f;
    case 3: return (float)uniform(r);
    case 4: return (float)range(r, 0.0, 10.0);
    default: return 100.0f;
    }
}

/* The structure of a scene: every choice that selects another vertex
 * program in Mesa (ffvertex_prog.c's state key), so that the scenes of
 * one structure share one compiled program and differ in every value.
 * Compiling the program is 86% of the test's time (perf, llvmpipe). */
typedef struct light_shape {
    bool on;
    int kind;          /* 0 directional, 1 point, 2 spot, 3 directional spot */
    bool cutoff_180;   /* a spot kind left at cutoff 180 */
    bool attenuated;   /* coefficients other than GL's (1, 0, 0) */
    bool exponent_0;
} light_shape;

typedef struct scene_shape {
    light_shape light[SL_MAX_LIGHTS];
    bool lighting, local_viewer, two_side, shininess_0, emission;
    sl_color_material color_material;
    int scale;         /* 0 none, 1 uniform, 2 per axis */
    sl_normalize_mode normalize;
} scene_shape;

static void random_shape(rng *r, scene_shape *sh)
{
    memset(sh, 0, sizeof *sh);
    int n = 1 + pick(r, SL_MAX_LIGHTS);
    /* n of the 8 slots, not always the first n. */
    for (int placed = 0; placed < n;) {
        light_shape *l = &sh->light[pick(r, SL_MAX_LIGHTS)];
        if (!l->on) {
            l->on = true;
            placed++;
        }
    }
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        light_shape *l = &sh->light[i];
        l->kind = pick(r, 4);
        l->cutoff_180 = l->kind >= 2 && chance(r, 0.15);
        l->attenuated = chance(r, 0.7);
        l->exponent_0 = chance(r, 0.25);
    }
    sh->lighting = !chance(r, 0.03);
    sh->local_viewer = chance(r, 0.4);
    sh->two_side = chance(r, 0.4);
    sh->shininess_0 = chance(r, 0.25);
    sh->emission = chance(r, 0.5);
    sh->color_material = (sl_color_material)pick(r, 6);
    sh->scale = pick(r, 3);
    sh->normalize = (sl_normalize_mode)pick(r, 3);
}

static void random_light(rng *r, const light_shape *sh, sl_light *l, int index)
{
    sl_light_gl_defaults(l, index);
    l->enabled = true;
    rgba(r, l->ambient);
    rgba(r, l->diffuse);
    rgba(r, l->specular);
    double d[3];
    unit_vector(r, d);
    if (sh->kind == 0 || sh->kind == 3) {
        double mag = chance(r, 0.5) ? 1.0 : log_range(r, 0.1, 10.0);
        for (int k = 0; k < 3; k++)
            l->position[k] = (float)(d[k] * mag);
        l->position[3] = 0.0f;
    } else {
        /* Anywhere around the vertices, inside their box too; w other
         * than 1 now and then (GL divides by it). */
        static const float ws[] = {1.0f, 1.0f, 1.0f, 0.5f, 2.0f, -1.0f};
        float w = ws[pick(r, 6)];
        for (int k = 0; k < 3; k++)
            l->position[k] = (float)(range(r, -5.0, 5.0) * w);
        l->position[3] = w;
    }
    if (sh->kind >= 2) {
        l->spot_cutoff = sh->cutoff_180 ? 180.0f : cutoff(r);
        l->spot_exponent = sh->exponent_0 ? 0.0f : exponent(r);
        double s[3];
        if (chance(r, 0.5)) {
            /* Roughly towards the vertices, so the cone lights some. */
            double to[3];
            if (sh->kind == 3)
                for (int k = 0; k < 3; k++)
                    to[k] = -l->position[k];
            else
                for (int k = 0; k < 3; k++)
                    to[k] = range(r, -1.0, 1.0) - l->position[k] / l->position[3];
            unit_vector(r, s);
            double len = sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
            double spread = range(r, 0.0, 0.6);
            for (int k = 0; k < 3; k++)
                s[k] = (len > 0.0 ? to[k] / len : 0.0) + spread * s[k];
        } else {
            unit_vector(r, s);
        }
        double mag = log_range(r, 0.2, 5.0); /* GL normalizes the direction */
        for (int k = 0; k < 3; k++)
            l->spot_direction[k] = (float)(s[k] * mag);
        if (l->spot_direction[0] == 0.0f && l->spot_direction[1] == 0.0f &&
            l->spot_direction[2] == 0.0f)
            l->spot_direction[2] = -1.0f;
    }
    if (sh->attenuated) {
        do {
            for (int k = 0; k < 3; k++)
                l->attenuation[k] = attenuation_factor(r);
        } while ((l->attenuation[0] == 0.0f && l->attenuation[1] == 0.0f &&
                  l->attenuation[2] == 0.0f) ||
                 (l->attenuation[0] == 1.0f && l->attenuation[1] == 0.0f &&
                  l->attenuation[2] == 0.0f));
    }
}

static float scale_factor(rng *r)
{
    double s = log_range(r, 0.2, 5.0);
    return (float)(chance(r, 0.1) ? -s : s);
}

/* What one random case draws: the scene, its rotation, the draw path and
 * the triangles. */
typedef struct diff_case {
    sl_scene scene;
    float rot_x, rot_y;
    sl_camera camera;              /* projection and orbit (camera.h) */
    sl_draw_path path;
    double mv[16];                 /* GL's modelview for the case */
    float obj[3 * TRIANGLES][3];   /* object-space positions handed to GL */
    probe_vertex v[3 * TRIANGLES]; /* eye-space position (obj through the
                                      modelview, in double), normal, facing */
} diff_case;

static void random_scene(rng *r, const scene_shape *sh, sl_scene *s)
{
    sl_scene_gl_defaults(s);
    snprintf(s->name, sizeof s->name, "%s", "random");
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (sh->light[i].on)
            random_light(r, &sh->light[i], &s->lights[i], i);
    rgba(r, s->model_ambient);
    s->local_viewer = sh->local_viewer;
    s->two_side = sh->two_side;
    s->color_material = sh->color_material;
    rgba(r, s->color);
    rgba(r, s->material.ambient);
    rgba(r, s->material.diffuse);
    rgba(r, s->material.specular);
    if (sh->emission)
        rgba(r, s->material.emission);
    s->material.shininess = sh->shininess_0 ? 0.0f : exponent(r);
    s->lighting = sh->lighting;
    if (sh->scale == 0) {
        s->scale[0] = s->scale[1] = s->scale[2] = 1.0f;
    } else if (sh->scale == 1) {
        s->scale[0] = s->scale[1] = s->scale[2] = scale_factor(r);
    } else {
        for (int k = 0; k < 3; k++)
            s->scale[k] = scale_factor(r);
    }
    s->normalize = sh->normalize;
}

static sl_headless *ctx;
static sl_renderer *renderer;

static sl_frame frame_of(const diff_case *c)
{
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &c->scene;
    f.rot_x = c->rot_x;
    f.rot_y = c->rot_y;
    f.camera = c->camera;
    f.path = c->path;
    return f;
}

/* The reference's scene for the case: ref's lights taken to eye space by
 * the matrices of their frames under the case's camera and rotation, as
 * the renderer sets them (reference.h). */
static void eye_reference(const diff_case *c, const sl_scene *ref, sl_scene *out)
{
    sl_reference_eye_scene(ref, &c->camera, c->rot_x, c->rot_y, out);
}

/* The modelview and projection the renderer sets for the case, read
 * from GL (in feedback mode, where the case is drawn: Mesa builds its
 * vertex program for the mode, once). */
static void renderer_matrices(const diff_case *c, double mv[16], double proj[16])
{
    GLfloat none[8];
    sl_frame f = frame_of(c);
    glFeedbackBuffer(8, GL_3D_COLOR, none);
    glRenderMode(GL_FEEDBACK);
    mesa_probe_state(renderer, &f, VIEW, VIEW, mv, proj);
    glRenderMode(GL_RENDER);
}

static void random_case(uint64_t seed, uint64_t index, diff_case *c)
{
    /* SCENES_PER_SHAPE consecutive scenes share a structure. */
    rng shape_rng = rng_for(seed ^ 0x5ca1ab1eULL, index / SCENES_PER_SHAPE);
    scene_shape shape;
    random_shape(&shape_rng, &shape);
    rng r = rng_for(seed, index);
    random_scene(&r, &shape, &c->scene);
    c->rot_x = chance(&r, 0.2) ? 0.0f : (float)range(&r, 0.0, 360.0);
    c->rot_y = chance(&r, 0.2) ? 0.0f : (float)range(&r, 0.0, 360.0);
    c->path = (sl_draw_path)pick(&r, SL_DRAW_COUNT);
    /* The camera and the light frames from a stream of their own, so the
     * scenes above stay the ones measured before the camera was drawn:
     * either projection, an orbit 7 times in 10, every light in any of
     * the three frames. */
    rng cr = rng_for(seed ^ 0xca3e7a5eULL, index);
    c->camera.projection = chance(&cr, 0.5) ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
    c->camera.yaw = chance(&cr, 0.3) ? 0.0f : (float)range(&cr, 0.0, 360.0);
    c->camera.pitch = chance(&cr, 0.3) ? 0.0f : (float)range(&cr, 0.0, 360.0);
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        c->scene.lights[i].frame = (sl_light_frame)pick(&cr, 3);
    /* The back faces' own material (GL_BACK) half the time, from a stream
     * of its own too: under two-sided lighting GL lights back faces with
     * it, otherwise it must change nothing.  Not beside a front shininess
     * of 0: Mesa's shininess-0 departure (reference.h) then depends on
     * both faces' exponents (measured: seed 0x5eed14d1ff scenes 16, 18,
     * 19), which the reference does not model. */
    rng br = rng_for(seed ^ 0xbac4fe11ULL, index);
    if (chance(&br, 0.5) && c->scene.material.shininess != 0.0f) {
        sl_material *b = &c->scene.back;
        c->scene.back_own = true;
        rgba(&br, b->ambient);
        rgba(&br, b->diffuse);
        rgba(&br, b->specular);
        if (chance(&br, 0.5))
            rgba(&br, b->emission);
        do
            b->shininess = exponent(&br);
        while (b->shininess == 0.0f);
    }
    sl_draw_path forced;
    const char *name = getenv("SL_DIFF_PATH");
    if (name && *name && sl_draw_parse(name, &forced))
        c->path = forced;
    double proj[16], pinv[16], minv[16];
    renderer_matrices(c, c->mv, proj);
    assert_true(mesa_probe_invert4(proj, pinv));
    assert_true(mesa_probe_invert4(c->mv, minv));
    for (int t = 0; t < TRIANGLES; t++) {
        double ndc[3][3], area;
        bool deep = chance(&r, 0.5);
        do {
            /* Inside the view volume with a margin (a clipped triangle
             * would come back with other vertices), in normalized device
             * coordinates, so for either projection. */
            for (int k = 0; k < 3; k++) {
                ndc[k][0] = range(&r, -0.93, 0.93);
                ndc[k][1] = range(&r, -0.93, 0.93);
                ndc[k][2] = deep ? range(&r, -0.8, 0.8) : range(&r, -0.15, 0.15);
            }
            area = 0.5 * ((ndc[1][0] - ndc[0][0]) * (ndc[2][1] - ndc[0][1]) -
                          (ndc[2][0] - ndc[0][0]) * (ndc[1][1] - ndc[0][1]));
        } while (fabs(area) < 0.01); /* a clear facing: GL takes it from the sign */
        for (int k = 0; k < 3; k++) {
            int vi = 3 * t + k;
            probe_vertex *v = &c->v[vi];
            double clip[4] = {ndc[k][0], ndc[k][1], ndc[k][2], 1.0}, e[4], o[4];
            for (int j = 0; j < 4; j++)
                e[j] = pinv[j] * clip[0] + pinv[4 + j] * clip[1] + pinv[8 + j] * clip[2] +
                       pinv[12 + j] * clip[3];
            for (int j = 0; j < 4; j++)
                e[j] /= e[3];
            for (int j = 0; j < 4; j++)
                o[j] = minv[j] * e[0] + minv[4 + j] * e[1] + minv[8 + j] * e[2] + minv[12 + j];
            for (int j = 0; j < 3; j++)
                c->obj[vi][j] = (float)(o[j] / o[3]);
            /* The eye position GL lights: the float object position
             * through GL's modelview, in double. */
            const float *p = c->obj[vi];
            for (int j = 0; j < 3; j++)
                v->pos[j] = c->mv[j] * p[0] + c->mv[4 + j] * p[1] + c->mv[8 + j] * p[2] +
                            c->mv[12 + j];
            double n[3];
            unit_vector(&r, n);
            double len = chance(&r, 0.6) ? 1.0 : log_range(&r, 0.3, 3.0);
            for (int j = 0; j < 3; j++)
                v->normal[j] = (float)(n[j] * len);
            v->back = area < 0.0; /* counter-clockwise in the window is the front */
        }
    }
}

/* --- the scene file that reproduces a case ----------------------------- */

static void put4(FILE *f, const char *key, const float v[4])
{
    fprintf(f, "%s = %.9g %.9g %.9g %.9g\n", key, (double)v[0], (double)v[1], (double)v[2],
            (double)v[3]);
}

static void put3(FILE *f, const char *key, const float v[3])
{
    fprintf(f, "%s = %.9g %.9g %.9g\n", key, (double)v[0], (double)v[1], (double)v[2]);
}

/* Writes s in scene.h's format (%.9g: every float comes back exactly),
 * with comment lines first.  False when the file cannot be written. */
static bool write_scene(const char *path, const sl_scene *s, const char *comment)
{
    static const char *const cm[] = {"off", "ambient", "diffuse", "ambient_and_diffuse",
                                     "specular", "emission"};
    static const char *const norm[] = {"off", "normalize", "rescale"};
    static const char *const shade[] = {"mode", "flat", "smooth"};
    FILE *f = fopen(path, "w");
    if (!f)
        return false;
    fputs(comment, f);
    fprintf(f, "[model]\n");
    put4(f, "ambient", s->model_ambient);
    fprintf(f, "local_viewer = %s\n", s->local_viewer ? "true" : "false");
    fprintf(f, "two_side = %s\n", s->two_side ? "true" : "false");
    fprintf(f, "color_material = %s\n", cm[s->color_material]);
    put4(f, "color", s->color);
    fprintf(f, "lighting = %s\n", s->lighting ? "true" : "false");
    fprintf(f, "object = %s\n", s->object == SL_OBJECT_FAN ? "fan" : "sphere");
    put3(f, "scale", s->scale);
    fprintf(f, "normalize = %s\n", norm[s->normalize]);
    fprintf(f, "shade = %s\n", shade[s->shade]);
    for (int face = 0; face < (s->back_own ? 2 : 1); face++) {
        const sl_material *m = face ? &s->back : &s->material;
        fprintf(f, "\n[%s]\n", face ? "back_material" : "material");
        put4(f, "ambient", m->ambient);
        put4(f, "diffuse", m->diffuse);
        put4(f, "specular", m->specular);
        put4(f, "emission", m->emission);
        fprintf(f, "shininess = %.9g\n", (double)m->shininess);
    }
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled)
            continue;
        fprintf(f, "\n[light%d]\n", i);
        put4(f, "position", l->position);
        put4(f, "ambient", l->ambient);
        put4(f, "diffuse", l->diffuse);
        put4(f, "specular", l->specular);
        put3(f, "spot_direction", l->spot_direction);
        fprintf(f, "spot_cutoff = %.9g\n", (double)l->spot_cutoff);
        fprintf(f, "spot_exponent = %.9g\n", (double)l->spot_exponent);
        put3(f, "attenuation", l->attenuation);
        fprintf(f, "light_frame = %s\n", sl_light_frame_name(l->frame));
    }
    return fclose(f) == 0;
}

static const char *out_dir(void)
{
    static char dir[512];
    snprintf(dir, sizeof dir, "%s/mesa_diff", SL_BINARY_DIR);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        snprintf(dir, sizeof dir, "%s", SL_BINARY_DIR);
    return dir;
}

/* --- the comparison ---------------------------------------------------- */

typedef struct diff_totals {
    long scenes, vertices, compared, skipped, failed_scenes, bad_vertices;
    long departed[3];     /* vertices where a departure shows, by bit */
    long departed_scenes; /* scenes with any such vertex */
    double max_levels, sum_sq;
    long channels;
} diff_totals;

static double env_number(const char *name, double fallback)
{
    const char *s = getenv(name);
    return s && *s ? strtod(s, NULL) : fallback;
}

static uint64_t env_u64(const char *name, uint64_t fallback)
{
    const char *s = getenv(name);
    return s && *s ? strtoull(s, NULL, 0) : fallback;
}

/* Largest channel difference, in levels of 255, of Mesa's float colour
 * from a reference colour; NaN counts as the worst. */
static double levels_apart(const float got[4], const double want[4])
{
    double worst = 0.0;
    for (int k = 0; k < 4; k++) {
        double d = fabs((double)got[k] - want[k]) * 255.0;
        if (!(d <= worst))
            worst = d;
    }
    return worst;
}

enum { NV = 3 * TRIANGLES };

/* Draws the case through the renderer in feedback mode: Mesa's colour
 * of every vertex. */
static void draw_case(uint64_t seed, uint64_t index, const diff_case *c, float got[NV][4])
{
    char err[512];
    float normals[NV][3];
    uint32_t idx[NV];
    for (int i = 0; i < NV; i++) {
        memcpy(normals[i], c->v[i].normal, sizeof normals[i]);
        idx[i] = (uint32_t)i;
    }
    sl_mesh mesh = {(float *)&c->obj[0][0], &normals[0][0], idx, NV, TRIANGLES, -1};
    sl_frame f = frame_of(c);
    if (!mesa_probe_feedback(renderer, &f, &mesh, VIEW, VIEW, got, err, sizeof err))
        fail_msg("seed %#llx scene %llu: %s", (unsigned long long)seed, (unsigned long long)index,
                 err);
}

static void report_failure(uint64_t seed, uint64_t index, const diff_case *c, int i,
                           const float got[4], const double driver[4], const double spec[4],
                           double d)
{
    const probe_vertex *v = &c->v[i];
    char path[700], note[1600];
    snprintf(path, sizeof path, "%s/fail-%016llx-%llu.ini", out_dir(), (unsigned long long)seed,
             (unsigned long long)index);
    snprintf(note, sizeof note,
             "; test_mesa_diff: seed %#llx scene %llu\n"
             "; --rotate %.9g,%.9g --camera %s --orbit %.9g,%.9g draw %s\n"
             "; vertex %d: eye (%.9g %.9g %.9g) normal (%.9g %.9g %.9g) %s\n"
             "; mesa %.6f %.6f %.6f %.6f\n"
             "; reference (driver's departures) %.6f %.6f %.6f %.6f\n"
             "; reference (specification) %.6f %.6f %.6f %.6f\n",
             (unsigned long long)seed, (unsigned long long)index, (double)c->rot_x,
             (double)c->rot_y, sl_projection_name(c->camera.projection), (double)c->camera.yaw,
             (double)c->camera.pitch, sl_draw_name(c->path), i, v->pos[0], v->pos[1], v->pos[2],
             (double)v->normal[0], (double)v->normal[1], (double)v->normal[2],
             v->back ? "back face" : "front face", (double)got[0], (double)got[1], (double)got[2],
             (double)got[3], driver[0], driver[1], driver[2], driver[3], spec[0], spec[1], spec[2],
             spec[3]);
    bool wrote = write_scene(path, &c->scene, note);
    printf("FAIL seed %#llx scene %llu: vertex %d is %.2f levels from the reference\n%s"
           "  scene file: %s%s\n"
           "  rerun: SL_DIFF_SEED=%#llx SL_DIFF_FIRST=%llu SL_DIFF_SCENES=1 "
           "test_mesa_diff random_scenes\n",
           (unsigned long long)seed, (unsigned long long)index, i, d, note, path,
           wrote ? "" : " (could not be written)", (unsigned long long)seed,
           (unsigned long long)index);
}

/* Compares Mesa's colours got with the reference of ref (the case's own
 * scene, or a changed one for the negative controls); returns how many
 * vertices are more than a level apart.  report: print the first and
 * write the scene file. */
static long compare_case(uint64_t seed, uint64_t index, const diff_case *c,
                         const sl_scene *scene, float got[NV][4], bool report, diff_totals *tot)
{
    const double *mv = c->mv;
    sl_scene eye;
    eye_reference(c, scene, &eye);
    const sl_scene *ref = &eye;
    unsigned named = sl_reference_departures(&c->scene);
    long bad = 0;
    bool departed = false;
    tot->scenes++;
    for (int i = 0; i < NV; i++) {
        const probe_vertex *v = &c->v[i];
        tot->vertices++;
        if (mesa_probe_near_jump(ref, mv, v, 0u) ||
            mesa_probe_near_jump(ref, mv, v, SL_DEPARTURE_ALL)) {
            tot->skipped++;
            continue;
        }
        tot->compared++;
        double spec[4], driver[4];
        mesa_probe_reference(ref, mv, v, 0u, spec);
        mesa_probe_reference(ref, mv, v, SL_DEPARTURE_ALL, driver);
        double d = levels_apart(got[i], driver);
        for (int k = 0; k < 4; k++) {
            double e = ((double)got[i][k] - driver[k]) * 255.0;
            tot->sum_sq += e * e;
            tot->channels++;
        }
        if (!(d <= tot->max_levels))
            tot->max_levels = d;
        if (getenv("SL_DIFF_VERBOSE"))
            printf("scene %llu vertex %2d %s: mesa %.4f %.4f %.4f %.4f  reference %.4f %.4f %.4f "
                   "%.4f  %.3f levels\n",
                   (unsigned long long)index, i, v->back ? "back " : "front", (double)got[i][0],
                   (double)got[i][1], (double)got[i][2], (double)got[i][3], driver[0], driver[1],
                   driver[2], driver[3], d);
        /* 1 level of 255: float arithmetic in Mesa against double here
         * is worth far less (the largest difference measured over 10 000
         * scenes, docs/accuracy.md, is a few hundredths of a level); more
         * than a level is a wrong equation or a wrong state. */
        if (!(d <= 1.0)) {
            if (report && bad == 0)
                report_failure(seed, index, c, i, got[i], driver, spec, d);
            bad++;
            continue;
        }
        if (levels_apart(got[i], spec) > 1.0) {
            /* Mesa is off the specification here: which listed departure
             * accounts for it, and is it one the scene names? */
            departed = true;
            for (unsigned b = 0; b < 3; b++) {
                double one[4];
                mesa_probe_reference(ref, mv, v, 1u << b, one);
                if (levels_apart(got[i], one) <= 1.0) {
                    tot->departed[b]++;
                    /* Only shininess 0 is a property of the scene alone;
                     * overflow depends on these random normals' lengths
                     * (the sphere's are unit), a cone's edge on the vertex. */
                    if ((1u << b) == SL_DEPARTURE_SHININESS_0 && !(named & (1u << b)))
                        fail_msg("seed %#llx scene %llu vertex %d: Mesa shows the departure "
                                 "'%s', which sl_reference_departures does not name",
                                 (unsigned long long)seed, (unsigned long long)index, i,
                                 sl_departure_name(1u << b));
                    break;
                }
            }
        }
    }
    if (departed)
        tot->departed_scenes++;
    if (bad) {
        tot->failed_scenes++;
        tot->bad_vertices += bad;
    }
    return bad;
}

static diff_case *new_case(uint64_t seed, uint64_t index)
{
    diff_case *c = malloc(sizeof *c);
    assert_non_null(c);
    random_case(seed, index, c);
    char err[512];
    if (!sl_scene_validate(&c->scene, err, sizeof err))
        fail_msg("seed %#llx scene %llu: the generator made an invalid scene: %s",
                 (unsigned long long)seed, (unsigned long long)index, err);
    return c;
}

static void random_scenes(void **state)
{
    (void)state;
    long n = (long)env_number("SL_DIFF_SCENES", DEFAULT_SCENES);
    uint64_t seed = env_u64("SL_DIFF_SEED", DEFAULT_SEED);
    uint64_t first = env_u64("SL_DIFF_FIRST", 0);
    diff_totals tot;
    memset(&tot, 0, sizeof tot);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    static float got[NV][4];
    for (long i = 0; i < n; i++) {
        uint64_t index = first + (uint64_t)i;
        diff_case *c = new_case(seed, index);
        draw_case(seed, index, c, got);
        compare_case(seed, index, c, &c->scene, got, true, &tot);
        free(c);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double secs = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("mesa_diff: seed %#llx scenes %llu..%llu: %ld scenes, %ld vertices, %ld compared, "
           "%ld on a jump of the equation (skipped); largest difference %.4f levels, rmse %.5f; "
           "departures seen at vertices: shininess-0-attenuated %ld, float-overflow %ld, "
           "spot-cone-edge %ld, in %ld scenes; %ld scenes failed; %.1f s\n",
           (unsigned long long)seed, (unsigned long long)first,
           (unsigned long long)(first + (uint64_t)n - 1), tot.scenes, tot.vertices, tot.compared,
           tot.skipped, tot.max_levels,
           tot.channels ? sqrt(tot.sum_sq / (double)tot.channels) : 0.0,
           tot.departed[0], tot.departed[2], tot.departed[1], tot.departed_scenes,
           tot.failed_scenes, secs);
    assert_int_equal(tot.failed_scenes, 0);
    /* Discontinuities are a thin set: at most one vertex in a hundred. */
    assert_true(tot.skipped * 100 <= tot.vertices);
}

/* Feedback mode runs Mesa's vertex program outside the rasterizer: its
 * colours must be the ones llvmpipe draws.  For a few vertices of random
 * scenes, the feedback colour against the pixel of a GL_FLAT triangle
 * whose last vertex it is (mesa_probe_pixel, through the same renderer
 * state): equal after the 8-bit conversion, within the one level a
 * round-half can move. */
static void feedback_matches_rendering(void **state)
{
    (void)state;
    static float got[NV][4];
    int checked = 0;
    /* Every scene compiles its programs anew (feedback and drawing need
     * two): few scenes, many vertices each. */
    for (uint64_t index = 0; index < 12; index++) {
        diff_case *c = new_case(DEFAULT_SEED, index);
        draw_case(DEFAULT_SEED, index, c, got);
        for (int i = 0; i < NV; i += 8) {
            uint8_t px[4];
            sl_frame f = frame_of(c);
            mesa_probe_pixel(renderer, &f, &c->v[i], NULL, px);
            double fb[4] = {got[i][0], got[i][1], got[i][2], got[i][3]};
            int d = mesa_probe_diff_u8(px, fb, false);
            if (d > 1)
                fail_msg("scene %llu vertex %d: feedback %.4f %.4f %.4f, drawn %d %d %d",
                         (unsigned long long)index, i, fb[0], fb[1], fb[2], px[0], px[1], px[2]);
            checked++;
        }
        free(c);
    }
    assert_true(checked >= 100);
}

/* The scene file a failure writes reproduces the scene exactly: written,
 * loaded by the lab's own parser, every field equal to the bit. */
static bool light_equal(const sl_light *a, const sl_light *b)
{
    return a->enabled == b->enabled && !memcmp(a->ambient, b->ambient, sizeof a->ambient) &&
           !memcmp(a->diffuse, b->diffuse, sizeof a->diffuse) &&
           !memcmp(a->specular, b->specular, sizeof a->specular) &&
           !memcmp(a->position, b->position, sizeof a->position) &&
           !memcmp(a->spot_direction, b->spot_direction, sizeof a->spot_direction) &&
           a->spot_cutoff == b->spot_cutoff && a->spot_exponent == b->spot_exponent &&
           !memcmp(a->attenuation, b->attenuation, sizeof a->attenuation) &&
           a->frame == b->frame;
}

static bool scene_equal(const sl_scene *a, const sl_scene *b)
{
    const sl_material *m = &a->material, *n = &b->material;
    bool same = a->lighting == b->lighting && a->local_viewer == b->local_viewer &&
                a->two_side == b->two_side && a->color_material == b->color_material &&
                !memcmp(a->model_ambient, b->model_ambient, sizeof a->model_ambient) &&
                !memcmp(a->color, b->color, sizeof a->color) &&
                !memcmp(m->ambient, n->ambient, sizeof m->ambient) &&
                !memcmp(m->diffuse, n->diffuse, sizeof m->diffuse) &&
                !memcmp(m->specular, n->specular, sizeof m->specular) &&
                !memcmp(m->emission, n->emission, sizeof m->emission) &&
                m->shininess == n->shininess && a->object == b->object &&
                !memcmp(a->scale, b->scale, sizeof a->scale) && a->normalize == b->normalize &&
                a->shade == b->shade;
    for (int i = 0; same && i < SL_MAX_LIGHTS; i++)
        same = a->lights[i].enabled ? light_equal(&a->lights[i], &b->lights[i])
                                    : !b->lights[i].enabled;
    return same;
}

static void scene_files_reproduce_the_scenes(void **state)
{
    (void)state;
    char path[600], err[512];
    snprintf(path, sizeof path, "%s/round-trip.ini", out_dir());
    for (uint64_t index = 0; index < 200; index++) {
        diff_case *c = new_case(DEFAULT_SEED, index);
        assert_true(write_scene(path, &c->scene, "; round trip\n"));
        sl_scene back;
        if (!sl_scene_load_file(path, &back, err, sizeof err))
            fail_msg("scene %llu: %s", (unsigned long long)index, err);
        if (!scene_equal(&c->scene, &back))
            fail_msg("scene %llu: %s does not load back as the scene written",
                     (unsigned long long)index, path);
        free(c);
    }
    remove(path);
}

/* Negative controls: the comparison notices a reference that is wrong
 * in one respect.  Each changes the scene the reference sees (Mesa draws
 * the true one) and must fail most scenes where the change matters. */
static void move_light(sl_scene *s)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (s->lights[i].enabled) {
            s->lights[i].position[0] += 0.25f;
            s->lights[i].position[1] -= 0.25f;
            return;
        }
}

/* The old reference's mistake: no spot factor for directional lights. */
static void directional_spots_ignored(sl_scene *s)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (s->lights[i].enabled && s->lights[i].position[3] == 0.0f)
            s->lights[i].spot_cutoff = 180.0f;
}

static void shininess_plus_one(sl_scene *s)
{
    if (s->material.shininess <= 127.0f)
        s->material.shininess += 1.0f;
}

static void two_side_flipped(sl_scene *s)
{
    s->two_side = !s->two_side;
}

/* The lab's mistake before the camera was drawn: every light set under
 * the identity (the eye frame), wherever its frame puts it. */
static void frames_ignored(sl_scene *s)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        s->lights[i].frame = SL_LIGHT_FRAME_EYE;
}

static void comparison_can_fail(void **state)
{
    (void)state;
    static void (*const mutate[])(sl_scene *) = {move_light, directional_spots_ignored,
                                                 shininess_plus_one, two_side_flipped,
                                                 frames_ignored};
    static const char *const names[] = {"light 0 moved by 0.35", "directional spots ignored",
                                        "shininess + 1", "two-sided flipped",
                                        "light frames ignored"};
    enum { MUTATIONS = sizeof mutate / sizeof mutate[0] };
    static float got[NV][4];
    long failed[MUTATIONS] = {0}, changed[MUTATIONS] = {0};
    for (uint64_t index = 0; index < 40; index++) {
        diff_case *c = new_case(DEFAULT_SEED, index);
        draw_case(DEFAULT_SEED, index, c, got);
        for (int m = 0; m < MUTATIONS; m++) {
            sl_scene wrong = c->scene;
            mutate[m](&wrong);
            /* Scenes where the change moves no vertex by 2 levels (an
             * unlit scene, no directional spot, ...) prove nothing. */
            const double *mv = c->mv;
            bool matters = false;
            sl_scene eye_right, eye_wrong;
            eye_reference(c, &c->scene, &eye_right);
            eye_reference(c, &wrong, &eye_wrong);
            for (int i = 0; i < NV && !matters; i++) {
                double a[4], b[4];
                mesa_probe_reference(&eye_right, mv, &c->v[i], SL_DEPARTURE_ALL, a);
                mesa_probe_reference(&eye_wrong, mv, &c->v[i], SL_DEPARTURE_ALL, b);
                for (int k = 0; k < 4; k++)
                    matters = matters || fabs(a[k] - b[k]) * 255.0 > 2.0;
            }
            if (!matters)
                continue;
            changed[m]++;
            diff_totals tot;
            memset(&tot, 0, sizeof tot);
            if (compare_case(DEFAULT_SEED, index, c, &wrong, got, false, &tot) > 0)
                failed[m]++;
        }
        free(c);
    }
    for (int m = 0; m < MUTATIONS; m++) {
        printf("%-26s failed %ld of the %ld scenes it changes\n", names[m], failed[m], changed[m]);
        assert_true(changed[m] >= 3);
        assert_int_equal(failed[m], changed[m]);
    }
}

/* The comparison takes the modelview from GL; the reference image takes
 * it from sl_reference_modelview_camera and the projection from
 * sl_camera_projection (camera.h), the camera at home.
 * They must be the renderer's: the same matrices to float precision. */
static void renderer_matrices_are_the_references(void **state)
{
    (void)state;
    for (uint64_t index = 0; index < 40; index++) {
        diff_case *c = new_case(DEFAULT_SEED, index);
        double mv[16], proj[16], want[16], o[6];
        renderer_matrices(c, mv, proj);
        sl_reference_modelview_camera(&c->camera, c->rot_x, c->rot_y, c->scene.scale, want);
        for (int k = 0; k < 16; k++)
            /* GL keeps float matrices: 1e-6 relative to the scale. */
            if (fabs(mv[k] - want[k]) > 1e-6 * (1.0 + fabs(want[k])))
                fail_msg("scene %llu: GL's modelview[%d] = %.9g, the reference's %.9g",
                         (unsigned long long)index, k, mv[k], want[k]);
        sl_camera_projection(&c->camera, VIEW, VIEW, o);
        const double rl = o[1] - o[0], tb = o[3] - o[2], fn = o[5] - o[4];
        /* glOrtho's and glFrustum's matrices (OpenGL 2.1 section 2.11.2). */
        double ortho[16] = {2.0 / rl, 0, 0, 0, 0, 2.0 / tb, 0, 0, 0, 0, -2.0 / fn, 0,
                            -(o[1] + o[0]) / rl, -(o[3] + o[2]) / tb, -(o[5] + o[4]) / fn, 1};
        double frustum[16] = {2.0 * o[4] / rl, 0, 0, 0, 0, 2.0 * o[4] / tb, 0, 0,
                              (o[1] + o[0]) / rl, (o[3] + o[2]) / tb, -(o[5] + o[4]) / fn, -1,
                              0, 0, -2.0 * o[5] * o[4] / fn, 0};
        const double *want_p = c->camera.projection == SL_PROJ_PERSPECTIVE ? frustum : ortho;
        for (int k = 0; k < 16; k++)
            if (fabs(proj[k] - want_p[k]) > 1e-6 * (1.0 + fabs(want_p[k])))
                fail_msg("scene %llu: GL's projection[%d] = %.9g, sl_camera_projection's %.9g",
                         (unsigned long long)index, k, proj[k], want_p[k]);
        free(c);
    }
}

static int setup(void)
{
    char err[256];
    ctx = sl_headless_create(VIEW, VIEW, err, sizeof err);
    if (!ctx) {
        fprintf(stderr, "%s\n", err);
        return -1;
    }
    renderer = sl_renderer_create();
    return renderer ? 0 : -1;
}

static void teardown(void)
{
    sl_renderer_destroy(renderer, true);
    sl_headless_destroy(ctx);
}

static const struct CMUnitTest mesa_diff_tests[] = {
    cmocka_unit_test(random_scenes),
    cmocka_unit_test(feedback_matches_rendering),
    cmocka_unit_test(scene_files_reproduce_the_scenes),
    cmocka_unit_test(comparison_can_fail),
    cmocka_unit_test(renderer_matrices_are_the_references),
};

int main(int argc, char **argv)
{
    if (setup() != 0)
        return 1;
    int rc = sl_test_main(argc, argv, mesa_diff_tests,
                          sizeof mesa_diff_tests / sizeof mesa_diff_tests[0], "mesa_diff_tests");
    teardown();
    return rc;
}
