/*
 * calls.h - a frame's GL calls as data: the operations and their
 * arguments, in the order GL gets them, built here from the frame once
 * every decision (camera, culling, light placement, mesh, path, adaptive
 * tolerance) is made.  gl/calls_run.c executes the list, codegen prints
 * the same list as the live panel and the C export, so the panel shows
 * the calls that ran (docs/design.md, "One list of the frame's calls").
 */
#ifndef SHADING_CALLS_H
#define SHADING_CALLS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/geom/mesh.h"
#include "core/geom/mesh_adaptive.h"
#include "core/geom/mesh_cache.h"
#include "core/state/adaptive_picks.h"
#include "core/state/frame.h"

/* GL's enumerants, with GL's own values (core has no GL header; the
 * executor checks each against <GL/gl.h> at compile time). */
enum {
    SL_GL_FALSE = 0,
    SL_GL_TRUE = 1,
    SL_GL_DEPTH_BUFFER_BIT = 0x0100,
    SL_GL_COLOR_BUFFER_BIT = 0x4000,
    SL_GL_LESS = 0x0201,
    SL_GL_FRONT = 0x0404,
    SL_GL_BACK = 0x0405,
    SL_GL_FRONT_AND_BACK = 0x0408,
    SL_GL_CCW = 0x0901,
    SL_GL_CULL_FACE = 0x0B44,
    SL_GL_LIGHTING = 0x0B50,
    SL_GL_LIGHT_MODEL_LOCAL_VIEWER = 0x0B51,
    SL_GL_LIGHT_MODEL_TWO_SIDE = 0x0B52,
    SL_GL_LIGHT_MODEL_AMBIENT = 0x0B53,
    SL_GL_COLOR_MATERIAL = 0x0B57,
    SL_GL_DEPTH_TEST = 0x0B71,
    SL_GL_NORMALIZE = 0x0BA1,
    SL_GL_BLEND = 0x0BE2,
    SL_GL_SCISSOR_TEST = 0x0C11,
    SL_GL_TEXTURE_2D = 0x0DE1,
    SL_GL_AMBIENT = 0x1200,
    SL_GL_DIFFUSE = 0x1201,
    SL_GL_SPECULAR = 0x1202,
    SL_GL_POSITION = 0x1203,
    SL_GL_SPOT_DIRECTION = 0x1204,
    SL_GL_SPOT_EXPONENT = 0x1205,
    SL_GL_SPOT_CUTOFF = 0x1206,
    SL_GL_CONSTANT_ATTENUATION = 0x1207,
    SL_GL_LINEAR_ATTENUATION = 0x1208,
    SL_GL_QUADRATIC_ATTENUATION = 0x1209,
    SL_GL_EMISSION = 0x1600,
    SL_GL_SHININESS = 0x1601,
    SL_GL_AMBIENT_AND_DIFFUSE = 0x1602,
    SL_GL_MODELVIEW = 0x1700,
    SL_GL_PROJECTION = 0x1701,
    SL_GL_LINE = 0x1B01,
    SL_GL_FILL = 0x1B02,
    SL_GL_FLAT = 0x1D00,
    SL_GL_SMOOTH = 0x1D01,
    SL_GL_CLIP_PLANE0 = 0x3000,
    SL_GL_LIGHT0 = 0x4000,
    SL_GL_RESCALE_NORMAL = 0x803A,
};

typedef enum sl_call_op {
    SL_CALL_VIEWPORT,       /* i[0..3]: x, y, w, h */
    SL_CALL_SCISSOR,        /* i[0..3] */
    SL_CALL_CLEAR_COLOR,    /* f[0..3] */
    SL_CALL_CLEAR,          /* e[0]: the mask */
    SL_CALL_MATRIX_MODE,    /* e[0] */
    SL_CALL_LOAD_IDENTITY,
    SL_CALL_ORTHO,          /* d[0..5]: left, right, bottom, top, near, far */
    SL_CALL_FRUSTUM,        /* d[0..5] */
    SL_CALL_ENABLE,         /* e[0] */
    SL_CALL_DISABLE,        /* e[0] */
    SL_CALL_DEPTH_FUNC,     /* e[0] */
    SL_CALL_FRONT_FACE,     /* e[0] */
    SL_CALL_CULL_FACE,      /* e[0] */
    SL_CALL_SHADE_MODEL,    /* e[0] */
    SL_CALL_POLYGON_MODE,   /* e[0] face, e[1] mode */
    SL_CALL_LIGHT_MODELFV,  /* e[0] pname, f[0..3] */
    SL_CALL_LIGHT_MODELI,   /* e[0] pname, e[1] value */
    SL_CALL_LIGHTFV,        /* e[0] light, e[1] pname, f[0..n-1] */
    SL_CALL_LIGHTF,         /* e[0] light, e[1] pname, f[0] */
    SL_CALL_MATERIALFV,     /* e[0] face, e[1] pname, f[0..3] */
    SL_CALL_MATERIALF,      /* e[0] face, e[1] pname, f[0] */
    SL_CALL_COLOR_MATERIAL, /* e[0] face, e[1] mode */
    SL_CALL_COLOR4FV,       /* f[0..3] */
    SL_CALL_TRANSLATEF,     /* f[0..2] */
    SL_CALL_ROTATEF,        /* f[0] degrees, f[1..3] axis; role: which angle */
    SL_CALL_SCALEF,         /* f[0..2] */
    SL_CALL_CLIP_PLANE,     /* e[0] plane, d[0..3] */
    SL_CALL_DRAW,           /* the list's geometry (sl_calls.draw) */
    SL_CALL_OP_COUNT
} sl_call_op;

/* Who reads a call.  Every call runs; the panel and the export write the
 * ones a program in a fresh context needs (SL_SHOW), the live panel also
 * a light's parameters at GL's initial value (so they can be edited).
 * The others set GL's initial value, keep the viewport's clear inside it,
 * or give a value GL replaces before using it (calls.c says which). */
typedef enum sl_call_show { SL_SHOW = 0, SL_SHOW_LIVE, SL_SHOW_NEVER } sl_call_show;

/* Where a call belongs: the export puts them in different functions. */
typedef enum sl_call_part {
    SL_PART_PROJECTION = 0, /* glViewport ... glMatrixMode(GL_MODELVIEW) */
    SL_PART_STATE,          /* lights, material, shading: init() in the export */
    SL_PART_CLEAR,
    SL_PART_MODELVIEW,      /* the camera, the lights in their frames, the model */
    SL_PART_DRAW,
    SL_PART_END,            /* back to filled, unculled, unclipped: for what follows */
} sl_call_part;

/* Which angle a glRotatef turns (the panel edits it, the export names it). */
typedef enum sl_call_role {
    SL_ROLE_NONE = 0,
    SL_ROLE_PITCH,
    SL_ROLE_YAW,
    SL_ROLE_ROT_X,
    SL_ROLE_ROT_Y,
} sl_call_role;

typedef struct sl_call {
    uint8_t op;    /* sl_call_op */
    uint8_t show;  /* sl_call_show */
    uint8_t part;  /* sl_call_part */
    uint8_t role;  /* sl_call_role */
    uint8_t n;     /* floats in f */
    bool with_next; /* the text declares this call's array with the next call's
                       (the lecture's three light colours, then three calls) */
    unsigned e[2];
    int i[4];
    float f[4];
    double d[6];
} sl_call;

/* What SL_CALL_DRAW draws. */
typedef enum sl_call_geometry {
    SL_GEOM_NONE = 0,  /* a state-only list (sl_render_begin) */
    SL_GEOM_FAN,       /* slides 33-38 */
    SL_GEOM_RECURSION, /* the slides' recursion, glBegin every frame (the lecture mesh) */
    SL_GEOM_MESH,      /* a cached mesh (kind, depth) along path */
    SL_GEOM_ADAPTIVE,  /* the adaptive mesh of this view */
} sl_call_geometry;

typedef struct sl_call_draw {
    sl_call_geometry what;
    sl_mesh_kind kind;
    int depth;
    sl_draw_path path;     /* resolved: never SL_DRAW_AUTO */
    bool face_normals;     /* the recursion: a face normal per triangle */
    const sl_mesh *mesh;   /* the CPU mesh when its GL copy must be made; NULL when
                              the GL copy for path exists (sl_calls_env.compiled) */
    bool rebuilt;          /* adaptive: a new mesh, so its old GL copy goes first */
    /* For the text: what the glBegin line says. */
    uint64_t triangles;
    sl_solid solid;
    sl_subdivision subdivision; /* the uniform mesh's (sl_subdivision_uniform) */
    sl_normals normals;
    /* The browser's GL_FLAT, lit (calls_run.h): each triangle's colour, 4
     * floats, from sl_calls_env.flat_colors; NULL elsewhere. */
    const float *face_rgba;
} sl_call_draw;

/* A frame has under 120 calls (8 lights of 11 calls each, and the rest). */
#define SL_CALLS_MAX 160

typedef struct sl_calls {
    sl_call v[SL_CALLS_MAX];
    int n;
    bool overflow;
    sl_call_draw draw;
} sl_calls;

/* The adaptive mesh a renderer draws, kept from frame to frame (plain
 * data; the renderer owns it with the mesh's GL copy): rebuilt when the
 * view's parameters change, 1-3 ms at 512². */
typedef struct sl_adaptive_slot {
    bool built;
    sl_adaptive_params params;
    sl_mesh mesh;
    sl_adaptive_stats stats;
    sl_adaptive_info info;
    double forced;        /* > 0: every adaptive frame is built with it */
    sl_adaptive_picks picks;
} sl_adaptive_slot;
void sl_adaptive_slot_free(sl_adaptive_slot *a);

/* What building a list that draws needs besides the frame: the meshes
 * (their CPU copies are fetched here, not while drawing), which GL
 * copies exist (bit 1 << path of compiled[kind][depth], kept by the
 * executor's owner) and the adaptive mesh.  A NULL env builds the text's
 * list: the same calls, no mesh fetched. */
/* A buffer of triangle colours, 4 floats each, owned by the renderer. */
typedef struct sl_face_colors {
    float *rgba;
    size_t cap; /* triangles */
} sl_face_colors;

typedef struct sl_calls_env {
    sl_mesh_cache *meshes;
    const uint8_t (*compiled)[SL_MESH_MAX_DEPTH + 1];
    sl_adaptive_slot *adaptive;
    double default_tolerance; /* an adaptive view not picked yet (render.h) */
    /* Non-NULL (the browser: calls_run.h): a lit GL_FLAT frame's mesh is
     * drawn from its CPU copy, each triangle in its provoking vertex's
     * colour, computed here (the buffer grows as needed). */
    sl_face_colors *flat_colors;
} sl_calls_env;

/* The calls of frame f in the viewport (x, y, w, h): projection, state,
 * the viewport's clear, modelview, the geometry (with_geometry; else a
 * draw of nothing, for sl_render_begin) and the end.  False with a
 * reason when the depth is out of range or a mesh cannot be built. */
bool sl_calls_build(sl_calls *c, const sl_frame *f, int x, int y, int w, int h,
                    bool with_geometry, sl_calls_env *env, char *err, size_t errlen);

/* The calls that follow a frame's geometry alone (sl_render_end). */
void sl_calls_end(sl_calls *c);

/* The path f's mesh goes to GL along: f->path, or for SL_DRAW_AUTO the
 * one measured best for a mesh of that many triangles (calls.c has the
 * figures). */
sl_draw_path sl_calls_path(const sl_frame *f);
sl_draw_path sl_calls_path_for(sl_draw_path path, uint64_t triangles);

/* GL's name of an enumerant the list uses ("GL_LIGHTING", "GL_LIGHT3"),
 * "?" for another. */
const char *sl_gl_name(unsigned e);

#endif
