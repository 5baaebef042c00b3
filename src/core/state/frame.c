/* frame.c - what one viewport shows (see frame.h). */
#include "core/state/frame.h"

#include <string.h>

#include "core/geom/mesh.h"

/* The geometry mode's row a frame of mode draws: its own, or for a
 * per-pixel view the compared mode's, which the error view draws and the
 * reference stands beside. */
static const sl_mode_info *geometry_mode(const sl_lab *lab, sl_mode mode)
{
    const sl_mode_info *info = sl_mode_at(mode);
    return !info || info->view == SL_VIEW_GEOMETRY ? info : sl_mode_at(sl_frame_compared(lab));
}

/* Why the state's adaptive subdivision does not apply to a frame drawing
 * geometry mode g (frame.h, sl_frame_adaptive), or NULL when it does. */
static const char *adaptive_why(const sl_state *s, const sl_mode_info *g)
{
    if (s->subdivision != SL_SUBDIV_ADAPTIVE)
        return "the subdivision is uniform";
    if (s->scene.object != SL_OBJECT_SPHERE)
        return "the fan has no mesh to refine";
    if (!g || !g->subdivided || g->faceted)
        return "only subdivide (3) draws the adaptive mesh";
    if (s->solid != SL_SOLID_ICOSAHEDRON)
        return "the adaptive mesh refines the icosahedron (S)";
    if (s->normals != SL_NORMALS_MODE && s->normals != SL_NORMALS_SPHERE)
        return "the adaptive mesh has sphere normals (V)";
    if (s->scene.scale[0] != 1.0f || s->scene.scale[1] != 1.0f || s->scene.scale[2] != 1.0f)
        return "the adaptive mesh models the unit sphere: the scene is scaled";
    if (s->scene.clip)
        return "cut open, the inside shows: the adaptive mesh keeps the hidden half coarse";
    return NULL;
}

sl_frame sl_frame_for(const sl_lab *lab, sl_mode mode)
{
    const sl_state *s = &lab->s;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s->scene;
    f.rot_x = s->rot_x;
    f.rot_y = s->rot_y;
    f.camera = s->camera;
    f.line = s->line;
    f.path = s->path;
    f.gizmo = lab->ov.gizmo;
    const sl_mode_info *info = sl_mode_at(mode);
    f.view = info ? info->view : SL_VIEW_GEOMETRY;
    const sl_mode_info *g = geometry_mode(lab, mode);
    f.faceted = g && g->faceted;
    f.depth = g && g->subdivided ? s->depth : 0;
    /* The state's normals replace the mode's; the solid and what the
     * midpoints do shape every geometry mode's mesh. */
    f.normals = s->normals;
    f.solid = s->solid;
    f.subdivision = s->subdivision;
    f.adaptive = adaptive_why(s, g) == NULL;
    /* The heat map compares pixels: in line mode most of the sphere would
     * be background against the reference's disc (rmse 93 at depth 3), so
     * the per-pixel views measure the filled geometry and say so. */
    if (f.view != SL_VIEW_GEOMETRY)
        f.line = false;
    return f;
}

bool sl_frame_adaptive(const sl_lab *lab, sl_mode mode, const char **why_not)
{
    const char *why = adaptive_why(&lab->s, geometry_mode(lab, mode));
    if (why_not)
        *why_not = why;
    return why == NULL;
}

sl_frame_counts sl_frame_count(const sl_frame *f)
{
    sl_frame_counts c;
    if (f->scene && f->scene->object == SL_OBJECT_FAN) {
        /* glBegin(GL_TRIANGLE_FAN): the centre and nine rim vertices, the
         * last on the first (slide 33's loop runs i = 0..8). */
        c.triangles = 8;
        c.vertices = 10;
        c.gl_vertices = 10;
        return c;
    }
    /* Slide 61's methods split into 4, 3 or 6 (mesh_variants.h); the
     * adaptive mesh's uniform stand-in is the pushed one. */
    const sl_subdivision sub = sl_subdivision_uniform(f->subdivision);
    c.triangles = sl_subdiv_triangles(f->solid, sub, f->depth);
    c.vertices = sl_subdiv_vertices(f->solid, sub, f->depth);
    c.gl_vertices = sl_frame_normals(f) == SL_NORMALS_FACE || f->path == SL_DRAW_IMMEDIATE
                        ? 3 * c.triangles
                        : c.vertices;
    return c;
}

sl_normals sl_frame_normals(const sl_frame *f)
{
    if (f->normals > SL_NORMALS_MODE && f->normals < SL_NORMALS_COUNT)
        return f->normals;
    return f->faceted ? SL_NORMALS_FACE : SL_NORMALS_SPHERE;
}

sl_mesh_kind sl_frame_mesh_kind(const sl_frame *f)
{
    sl_solid solid = f->solid >= 0 && f->solid < SL_SOLID_COUNT ? f->solid : SL_SOLID_ICOSAHEDRON;
    return sl_mesh_kind_of(solid, sl_subdivision_uniform(f->subdivision), sl_frame_normals(f));
}

bool sl_frame_is_lecture_mesh(const sl_frame *f)
{
    sl_mesh_kind k = sl_frame_mesh_kind(f);
    return k == SL_MESH_SMOOTH || k == SL_MESH_FACETED;
}

bool sl_frame_culls(const sl_frame *f)
{
    const sl_scene *s = f->scene;
    if (f->no_cull || f->line || !s || s->object != SL_OBJECT_SPHERE || s->two_side || s->clip)
        return false;
    /* GL_BACK is decided by the winding in window space: an odd number of
     * negative scale factors mirrors the sphere and makes its outside
     * faces wind clockwise, so culling would remove the visible half. */
    return (s->scale[0] < 0.0f) == (s->scale[1] < 0.0f) ? s->scale[2] > 0.0f
                                                         : s->scale[2] < 0.0f;
}

sl_mode sl_frame_compared(const sl_lab *lab)
{
    return sl_mode_is_geometry(lab->s.compared) ? lab->s.compared : SL_MODE_SUBDIVIDE;
}

