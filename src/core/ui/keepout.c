/* keepout.c - what the overlays leave alone in a cell (see keepout.h). */
#include "core/ui/keepout.h"

#include <math.h>
#include <stdio.h>

#include "core/math/decimal.h"

static double scene_extent(const sl_scene *s)
{
    double e = 1.0;
    for (int i = 0; i < 3; i++)
        if (fabs(s->scale[i]) > e)
            e = fabs(s->scale[i]);
    return e;
}

void sl_layout_disc(sl_box cell, int *cx, int *cy, int *r)
{
    int m = cell.w < cell.h ? cell.w : cell.h;
    *cx = cell.x + cell.w / 2;
    *cy = cell.y + cell.h / 2;
    /* The unit sphere in a view of +-1.5 on the smaller side. */
    *r = (int)ceil(m / 3.0);
}

void sl_keep_disc(sl_box cell, const sl_scene *s, int *cx, int *cy, int *r)
{
    sl_layout_disc(cell, cx, cy, r);
    *r = (int)ceil(*r * scene_extent(s) * 1.03) + SL_HUD_DISC_MARGIN;
}

/* A point of a marker (relative to the sphere's centre, along the eye
 * frame's axes, as sl_light_as_drawn gives it) in the cell's pixels.  Both
 * projections show +-1.5 on the smaller side in the plane through the
 * sphere's centre (camera.h); glFrustum scales a point at depth z_e by
 * 6 / z_e.  False when the point is nearer than the near plane or farther
 * than the far one: GL clips it in either projection. */
static bool project(const sl_camera *c, const double p[3], sl_box cell, double out[2])
{
    double depth = SL_CAMERA_DISTANCE - p[2];
    if (!(depth >= SL_CAMERA_NEAR && depth <= SL_CAMERA_FAR))
        return false;
    double s = c && c->projection == SL_PROJ_PERSPECTIVE ? SL_CAMERA_DISTANCE / depth : 1.0;
    double ppu = (cell.w < cell.h ? cell.w : cell.h) / 3.0; /* pixels per view unit */
    out[0] = cell.x + cell.w / 2.0 + p[0] * s * ppu;
    out[1] = cell.y + cell.h / 2.0 + p[1] * s * ppu;
    return true;
}

/* Where gizmo.c draws a light, in the cell's pixels: a positional light's
 * cross (0.1 each way along the three axes), a directional light's arrow
 * from 1.15 to 1.7 along its direction with its head and end cross (within
 * 0.12 of either end).  lo and hi bound the lines, at is where the light
 * is (a positional light's centre; the arrow's head, nearest the sphere,
 * for a directional one); clipped, that point is beyond the near or far
 * plane and nothing of the marker is placed. */
typedef struct marker {
    double lo[2], hi[2], at[2];
    bool clipped;
} marker;

static void grow(marker *m, const double q[2])
{
    for (int k = 0; k < 2; k++) {
        m->lo[k] = q[k] < m->lo[k] ? q[k] : m->lo[k];
        m->hi[k] = q[k] > m->hi[k] ? q[k] : m->hi[k];
    }
}

static bool marker_px(const sl_camera *c, const sl_light *l, sl_box cell, marker *m)
{
    if (!l->enabled)
        return false;
    const float *p = l->position;
    double end[2][3], pad;
    int ends = 1;
    if (p[3] == 0.0f) {
        double n = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
        if (!(n > 0.0) || !isfinite(n))
            return false;
        for (int k = 0; k < 3; k++) {
            end[0][k] = 1.15 * p[k] / n;
            end[1][k] = 1.7 * p[k] / n;
        }
        ends = 2;
        pad = 0.12;
    } else {
        for (int k = 0; k < 3; k++)
            end[0][k] = (double)p[k] / p[3];
        if (!isfinite(end[0][0]) || !isfinite(end[0][1]) || !isfinite(end[0][2]))
            return false;
        pad = 0.1;
    }
    m->lo[0] = m->lo[1] = INFINITY;
    m->hi[0] = m->hi[1] = -INFINITY;
    m->clipped = !project(c, end[0], cell, m->at);
    if (m->clipped) {
        m->lo[0] = m->hi[0] = m->at[0] = cell.x - 1e6;
        m->lo[1] = m->hi[1] = m->at[1] = cell.y - 1e6;
        return true;
    }
    if (ends == 1) {
        /* The cross's six ends: in perspective its z line's ends move out
         * or in with their depth. */
        for (int k = 0; k < 6; k++) {
            double q[3] = {end[0][0], end[0][1], end[0][2]}, w[2];
            q[k / 2] += k % 2 ? pad : -pad;
            if (project(c, q, cell, w))
                grow(m, w);
        }
        grow(m, m->at);
        return true;
    }
    /* The arrow: the corners of a cube of half-side pad round each end
     * (its head and end cross lie within), in the ortho view the lines'
     * extent, in perspective a little more. */
    for (int e = 0; e < ends; e++)
        for (int corner = 0; corner < 8; corner++) {
            double q[3], w[2];
            for (int k = 0; k < 3; k++)
                q[k] = end[e][k] + (corner >> k & 1 ? pad : -pad);
            if (project(c, q, cell, w))
                grow(m, w);
        }
    return true;
}

static int clampi(double v)
{
    return v < -1e6 ? -1000000 : v > 1e6 ? 1000000 : (int)floor(v);
}

bool sl_layout_marker(const sl_camera *c, const sl_scene *s, int i, sl_box cell, sl_box *out)
{
    marker m;
    if (i < 0 || i >= SL_MAX_LIGHTS || !marker_px(c, &s->lights[i], cell, &m) || m.clipped)
        return false;
    /* Two pixels more each way for the lines' width and rounding. */
    int x0 = clampi(m.lo[0]) - 2, x1 = clampi(m.hi[0]) + 3;
    int y0 = clampi(m.lo[1]) - 2, y1 = clampi(m.hi[1]) + 3;
    *out = sl_box_make(x0, y0, x1 - x0, y1 - y0);
    return true;
}

sl_marker_fit sl_marker_fit_of(const sl_camera *c, const sl_light *l, sl_box cell)
{
    marker m;
    if (!marker_px(c, l, cell, &m))
        return SL_MARKER_NONE;
    double x0 = cell.x, x1 = (double)cell.x + cell.w, y0 = cell.y, y1 = (double)cell.y + cell.h;
    /* A line ending on the cell's edge still lights its last pixel (the
     * diamond-exit rule of OpenGL 2.1 section 3.4.1), so the edge itself
     * is inside. */
    if (m.lo[0] >= x0 && m.hi[0] <= x1 && m.lo[1] >= y0 && m.hi[1] <= y1)
        return SL_MARKER_INSIDE;
    if (!m.clipped && m.at[0] >= x0 && m.at[0] <= x1 && m.at[1] >= y0 && m.at[1] <= y1)
        return SL_MARKER_CUT;
    return SL_MARKER_OUTSIDE;
}

bool sl_marker_note(const sl_camera *c, const sl_light *l, const sl_light *set, int i,
                    sl_box cell, char *buf, size_t len)
{
    /* A directional light has no place to name, and its arrow's head (1.15
     * along the direction) is always in the view: only its far end can be
     * cut, and the direction still reads. */
    if (l->position[3] == 0.0f || set->position[3] == 0.0f)
        return false;
    sl_marker_fit f = sl_marker_fit_of(c, l, cell);
    if (f != SL_MARKER_CUT && f != SL_MARKER_OUTSIDE)
        return false;
    const float *p = set->position;
    char x[SL_DECIMAL_MAX], y[SL_DECIMAL_MAX], z[SL_DECIMAL_MAX];
    /* "light 1 at (1.5, -1.0, 1.5) world: on the edge" is 46 characters,
     * which the HUD fits at 300x300 in two lines ("(world frame)" did not). */
    snprintf(buf, len, "light %d at (%s, %s, %s) %s: %s", i, sl_decimal_float(p[0] / p[3], x),
             sl_decimal_float(p[1] / p[3], y), sl_decimal_float(p[2] / p[3], z),
             sl_light_frame_name(set->frame), f == SL_MARKER_CUT ? "on the edge" : "outside the view");
    return true;
}
