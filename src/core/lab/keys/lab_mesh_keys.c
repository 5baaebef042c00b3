/* lab_mesh_keys.c - the normals, midpoint and solid keys (see lab_mesh_keys.h). */
#include "core/lab/keys/lab_mesh_keys.h"

#include <stdio.h>

#include "core/state/frame.h"

static sl_action redraw(const char *message)
{
    sl_action a = {SL_ACT_REDRAW, message};
    return a;
}

/* True when the current picture cannot show a change of the mesh: the
 * fan has none, the reference is the exact sphere per pixel (the error
 * view draws the compared mode's mesh and the compare view every mode's,
 * so they show the change). */
static bool no_mesh_shown(const sl_lab *lab)
{
    return lab->s.scene.object == SL_OBJECT_FAN ||
           (!lab->ov.compare && sl_frame_for(lab, lab->s.mode).view == SL_VIEW_REFERENCE);
}

sl_action sl_key_normals(sl_lab *lab, int key)
{
    (void)key;
    sl_state *s = &lab->s;
    s->normals = (sl_normals)((s->normals + 1) % SL_NORMALS_COUNT);
    if (no_mesh_shown(lab))
        return redraw(s->scene.object == SL_OBJECT_FAN
                          ? "normals changed for the sphere: the fan is unlit, it has none"
                          : "normals changed: the reference is the exact sphere per pixel: "
                            "press 1 2 3 6 (5: its error)");
    static const char *const said[SL_NORMALS_COUNT] = {
        "normals: the mode's (flat and faceted: face, the others: sphere)",
        "normals: face, one per triangle (slide 55)",
        "normals: the average of the adjacent faces' (slides 46-47)",
        "normals: the exact sphere's, the vertex's direction (slide 57)",
    };
    return redraw(said[s->normals]);
}

/* M's order: the three ways of bisecting the sides (pushed, left on the
 * faces, pushed where the error is), then slide 61's other two methods. */
static sl_subdivision next_subdivision(sl_subdivision sub)
{
    static const sl_subdivision order[SL_SUBDIV_ALL] = {
        SL_SUBDIV_PUSH, SL_SUBDIV_BISECT, SL_SUBDIV_ADAPTIVE, SL_SUBDIV_CENTRE, SL_SUBDIV_ANGLES,
    };
    for (int i = 0; i < SL_SUBDIV_ALL; i++)
        if (order[i] == sub)
            return order[(i + 1) % SL_SUBDIV_ALL];
    return SL_SUBDIV_PUSH;
}

static sl_action adaptive_said(sl_lab *lab)
{
    const char *why = NULL;
    if (no_mesh_shown(lab))
        return redraw("midpoints adaptive, for the sphere: not shown in this view (press 3)");
    if (!lab->ov.compare && !sl_frame_adaptive(lab, lab->s.mode, &why))
        return redraw(why && lab->s.mode != SL_MODE_SUBDIVIDE
                          ? "midpoints adaptive: only subdivide (3) draws the adaptive mesh"
                          : why);
    return redraw("midpoints adaptive: split only where the picture's error is, the "
                  "outline and the highlight, for this view (p: see the triangles)");
}

static sl_action sides_said(sl_lab *lab)
{
    const bool bisect = lab->s.subdivision == SL_SUBDIV_BISECT;
    if (no_mesh_shown(lab))
        return redraw(bisect ? "midpoints left on the faces, for the sphere: not shown in this "
                               "view (press 3 or 6)"
                             : "midpoints pushed onto the sphere, for the sphere: not shown in "
                               "this view (press 3 or 6)");
    if (lab->s.depth == 0 || (!lab->ov.compare && sl_frame_for(lab, lab->s.mode).depth == 0))
        return redraw(bisect ? "midpoints left on the faces: depth 0 has none (press 3 or 6, "
                               "then +)"
                             : "midpoints pushed onto the sphere: depth 0 has none (press 3 or "
                               "6, then +)");
    return redraw(bisect ? "midpoints left on the faces: the silhouette stays the solid's at "
                           "any depth (slides 60-61)"
                         : "midpoints pushed onto the sphere: the silhouette rounds (slides "
                           "62-63)");
}

/* Slide 61's other two methods, named in its words, with the count the
 * picture has (the angles' 6 per triangle cap the depth: + says so). */
static sl_action slide61_said(sl_lab *lab)
{
    sl_state *s = &lab->s;
    const bool centre = s->subdivision == SL_SUBDIV_CENTRE;
    const char *name = centre ? "computing center" : "bisecting angles";
    const char *how = centre ? "3 triangles from each, at its centroid"
                             : "6 triangles from each, by its angle bisectors";
    const int cap = sl_subdivision_max_depth(s->subdivision, lab->max_depth);
    char capped[48] = "";
    if (s->depth > cap) {
        snprintf(capped, sizeof capped, " (depth %d is past its cap)", s->depth);
        s->depth = cap;
    }
    if (no_mesh_shown(lab)) {
        snprintf(lab->said, sizeof lab->said,
                 "%s (slide 61), for the sphere: not shown in this view (press 3 or 6)", name);
        return redraw(lab->said);
    }
    const int depth = lab->ov.compare ? s->depth : sl_frame_for(lab, s->mode).depth;
    if (depth == 0) {
        snprintf(lab->said, sizeof lab->said,
                 "%s (slide 61): depth 0 has none (press 3 or 6, then +)", name);
        return redraw(lab->said);
    }
    snprintf(lab->said, sizeof lab->said, "%s (slide 61): %s, pushed: %llu triangles at depth %d%s",
             name, how, (unsigned long long)sl_subdiv_triangles(s->solid, s->subdivision, depth),
             depth, capped);
    return redraw(lab->said);
}

sl_action sl_key_subdivision(sl_lab *lab, int key)
{
    (void)key;
    sl_state *s = &lab->s;
    s->subdivision = next_subdivision(s->subdivision);
    if (s->subdivision == SL_SUBDIV_ADAPTIVE)
        return adaptive_said(lab);
    if (s->subdivision == SL_SUBDIV_CENTRE || s->subdivision == SL_SUBDIV_ANGLES)
        return slide61_said(lab);
    return sides_said(lab);
}

sl_action sl_key_solid(sl_lab *lab, int key)
{
    (void)key;
    sl_state *s = &lab->s;
    s->solid = (sl_solid)((s->solid + 1) % SL_SOLID_COUNT);
    if (no_mesh_shown(lab))
        return redraw(s->scene.object == SL_OBJECT_FAN
                          ? "solid changed for the sphere: the fan is drawn as slide 33 draws it"
                          : "solid changed: the reference is the exact sphere, no mesh: press "
                            "1 2 3 6 (5: its error)");
    static const char *const said[SL_SOLID_COUNT] = {
        "solid: icosahedron, 20 faces, the lecture's (slides 52-53)",
        "solid: octahedron, 8 faces: further from the sphere at every depth (e: error)",
        "solid: tetrahedron, 4 faces: furthest from the sphere (e: error)",
    };
    return redraw(said[s->solid]);
}
