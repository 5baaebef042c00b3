/*
 * frame.h - what one viewport shows: the lab's state reduced to what GL
 * needs (no GL here, so the GL-call text and the tests can build frames
 * without a context).
 */
#ifndef SHADING_FRAME_H
#define SHADING_FRAME_H

#include <stdbool.h>
#include <stdint.h>

#include "core/scene/camera.h"
#include "core/geom/draw_path.h"
#include "core/geom/mesh_cache.h"
#include "core/state/state.h"
#include "core/scene/scene.h"

/* What one viewport shows: the lab's state reduced to what GL needs. */
typedef struct sl_frame {
    const sl_scene *scene;
    float rot_x, rot_y;  /* degrees */
    sl_camera camera;    /* projection and orbit; zero is the lecture's view */
    bool line;           /* GL_LINE polygon mode */
    bool faceted;        /* face normals + GL_FLAT, else sphere normals + GL_SMOOTH
                            (unless normals says otherwise: then GL_FLAT alone) */
    int depth;           /* subdivision depth of the geometry */
    sl_normals normals;  /* zero: as faceted says; else these normals (sl_frame_normals) */
    sl_solid solid;      /* the solid subdivided; zero: the icosahedron */
    sl_subdivision subdivision; /* zero: midpoints pushed onto the sphere */
    bool adaptive;       /* the adaptive mesh for this view (sl_frame_adaptive says
                            when the state's subdivision gives it) */
    sl_draw_path path;
    sl_frame_view view;  /* zero (geometry) unless sl_frame_for says otherwise */
    bool no_cull;        /* culling forced off; otherwise sl_frame_culls decides */
    bool gizmo;          /* the light gizmo (z): a marker at each positional light,
                            an arrow for a directional one, a spotlight's cone;
                            off unless asked for, so never in a golden by chance */
} sl_frame;

/* The frame a lab state asks for in a given mode (the compare view asks
 * for several), from the mode's row (mode.h): flat -> faceted depth 0,
 * interpolate -> smooth depth 0, subdivide -> smooth at the state's depth;
 * the state's scene lights it, its path draws it. */
sl_frame sl_frame_for(const sl_lab *lab, sl_mode mode);
/* What a frame sends to GL: the triangles, the distinct vertices and the
 * vertices GL is handed (every triangle's three for the faceted copy and
 * the immediate path, the shared ones otherwise).  The fan of slides
 * 33-38 is 8 triangles on 10 vertices whatever the depth; a per-pixel
 * view counts the geometry it compares. */
typedef struct sl_frame_counts {
    uint64_t triangles, vertices, gl_vertices;
} sl_frame_counts;
sl_frame_counts sl_frame_count(const sl_frame *f);

/* The normals the frame draws with: face, average or sphere (its normals,
 * or when zero face for a faceted frame and sphere otherwise), and the
 * mesh cache's kind of its mesh (mesh_cache.h). */
sl_normals sl_frame_normals(const sl_frame *f);
sl_mesh_kind sl_frame_mesh_kind(const sl_frame *f);
/* True when the frame draws the lecture's own mesh: the icosahedron,
 * pushed, with face or sphere normals (what the immediate path's
 * recursion and the exported C draw). */
bool sl_frame_is_lecture_mesh(const sl_frame *f);

/* Whether a frame of the state's subdivision "adaptive" draws the
 * adaptive mesh (mesh_adaptive.h): in subdivide mode, of the icosahedron
 * with sphere normals, for the sphere at scale 1 and not cut open (the
 * generator models the unit sphere seen from outside, and refines the
 * hidden half least).  Elsewhere the frame draws the pushed icosphere at
 * the state's depth, as the uniform subdivision does; why_not (may be
 * NULL) then says why, for the key's message. */
bool sl_frame_adaptive(const sl_lab *lab, sl_mode mode, const char **why_not);

/* What the renderer drew for the last adaptive frame (render.h): the
 * adaptive mesh is the view's, so its counts are known once it is built,
 * not from the depth as sl_frame_count's are. */
typedef struct sl_adaptive_info {
    bool drawn;                    /* an adaptive mesh was drawn since creation */
    uint32_t triangles, vertices;  /* of the last one drawn */
    int deepest;                   /* its finest level */
    double tolerance;              /* the tolerance it was built with, levels */
    double interior_rmse;          /* measured when the tolerance was picked; < 0
                                      for the default (not picked) */
} sl_adaptive_info;

/* The geometry mode the error view measures: the state's compared mode,
 * or subdivide when that is not a geometry mode. */
sl_mode sl_frame_compared(const sl_lab *lab);

/* Whether the frame culls back faces (glCullFace(GL_BACK)): the closed,
 * opaque sphere in fill mode, where a back face is never seen; it halves
 * the triangles set up, the cost of a deep frame on llvmpipe.  Not in line
 * mode (the back edges are part of the lesson), not with two-sided
 * lighting or a clip plane (back faces are seen), not for the fan (flat,
 * drawn as the slide draws it), not under a mirroring scale (it turns the
 * front faces' winding round), and not when no_cull forces it off.
 * Culled and unculled images differ only on outline pixels, where a front
 * and a back face tie and GL's rasterization rules give the pixel to
 * either (tests/test_cull.c). */
bool sl_frame_culls(const sl_frame *f);


#endif
