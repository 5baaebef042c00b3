/* reference.c - GL's lighting equation in double, the per-pixel reference
 * image, error figures and the heat map (see reference.h).  Independent of
 * render.c on purpose: it re-derives everything from the spec and from
 * what Mesa was measured to do, so the two can check each other.  Over 500
 * lines: the equation, the image, the error figures and the heat map are
 * measured together and share the spec's edge cases. */
#include "core/light/reference.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/math/vec.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Column-major 4x4 product r = a * b (r may not alias). */
static void mul4(const double a[16], const double b[16], double r[16])
{
    for (int c = 0; c < 4; c++)
        for (int row = 0; row < 4; row++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
}

static void identity4(double m[16])
{
    memset(m, 0, 16 * sizeof *m);
    m[0] = m[5] = m[10] = m[15] = 1.0;
}

/* glRotatef's matrix for a rotation about a coordinate axis. */
static void rotate_axis(double deg, int axis, double m[16])
{
    double a = deg * M_PI / 180.0, c = cos(a), s = sin(a);
    identity4(m);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i * 4 + i] = c;
    m[j * 4 + j] = c;
    m[i * 4 + j] = s;  /* column i, row j */
    m[j * 4 + i] = -s; /* column j, row i */
}

void sl_reference_modelview(double rot_x, double rot_y, const float scale[3], double m[16])
{
    double rx[16], ry[16], sc[16], t[16];
    rotate_axis(rot_x, 0, rx);
    rotate_axis(rot_y, 1, ry);
    identity4(sc);
    sc[0] = scale[0];
    sc[5] = scale[1];
    sc[10] = scale[2];
    mul4(rx, ry, t);
    mul4(t, sc, m);
}

void sl_reference_view(const sl_camera *c, double v[16])
{
    double t[16], rx[16], ry[16], tr[16];
    identity4(t);
    t[14] = -SL_CAMERA_DISTANCE;
    rotate_axis(c->pitch, 0, rx);
    rotate_axis(-(double)c->yaw, 1, ry);
    mul4(t, rx, tr);
    mul4(tr, ry, v);
}

void sl_reference_modelview_camera(const sl_camera *c, double rot_x, double rot_y,
                                   const float scale[3], double m[16])
{
    double v[16], model[16];
    sl_reference_view(c, v);
    sl_reference_modelview(rot_x, rot_y, scale, model);
    mul4(v, model, m);
}

void sl_reference_eye_scene(const sl_scene *s, const sl_camera *c, double rot_x, double rot_y,
                            sl_scene *out)
{
    static const float one[3] = {1.0f, 1.0f, 1.0f};
    double view[16], world_model[16], id[16];
    identity4(id);
    sl_reference_view(c, view);
    /* Model-frame lights are set after the rotations, before glScalef. */
    sl_reference_modelview_camera(c, rot_x, rot_y, one, world_model);
    *out = *s;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        sl_light *l = &out->lights[i];
        const double *m = l->frame == SL_LIGHT_FRAME_EYE     ? id
                          : l->frame == SL_LIGHT_FRAME_MODEL ? world_model
                                                             : view;
        double p[4], d[3];
        for (int r = 0; r < 4; r++)
            p[r] = m[r] * l->position[0] + m[4 + r] * l->position[1] + m[8 + r] * l->position[2] +
                   m[12 + r] * l->position[3];
        for (int r = 0; r < 3; r++)
            d[r] = m[r] * l->spot_direction[0] + m[4 + r] * l->spot_direction[1] +
                   m[8 + r] * l->spot_direction[2];
        for (int k = 0; k < 4; k++)
            l->position[k] = (float)p[k];
        for (int k = 0; k < 3; k++)
            l->spot_direction[k] = (float)d[k];
        l->frame = SL_LIGHT_FRAME_EYE;
    }
}

/* The inverse of the upper 3x3 of a column-major 4x4, column-major 3x3;
 * false when it is singular. */
static bool inverse3(const double m[16], double inv[9], double *det_out)
{
    double a = m[0], b = m[4], c = m[8];  /* row 0 */
    double d = m[1], e = m[5], f = m[9];  /* row 1 */
    double g = m[2], h = m[6], i = m[10]; /* row 2 */
    double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    double det = a * A + b * B + c * C;
    if (det_out)
        *det_out = det;
    if (det == 0.0 || !isfinite(det))
        return false;
    /* inv = adj / det; adj[row][col] = cofactor[col][row]. */
    double r[3][3] = {
        {A, -(b * i - c * h), b * f - c * e},
        {B, a * i - c * g, -(a * f - c * d)},
        {C, -(a * h - b * g), a * e - b * d},
    };
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++)
            inv[col * 3 + row] = r[row][col] / det;
    return true;
}

static void eye_normal_d(const sl_scene *s, const double m[16], const double n[3], double out[3])
{
    double inv[9];
    if (!inverse3(m, inv, NULL)) {
        out[0] = out[1] = out[2] = 0.0;
        return;
    }
    /* Row vector n times inv (spec 2.11.3): out_j = sum_k n_k inv[k][j]. */
    for (int j = 0; j < 3; j++)
        out[j] = n[0] * inv[j * 3 + 0] + n[1] * inv[j * 3 + 1] + n[2] * inv[j * 3 + 2];
    if (s->normalize == SL_NORMALIZE_RESCALE) {
        /* Spec 2.11.3 and Mesa's _ModelViewInvScale: 1 / |third row of
         * the inverse|; exact for uniform scale only. */
        double f2 = inv[2] * inv[2] + inv[5] * inv[5] + inv[8] * inv[8];
        if (f2 > 0.0) {
            double f = 1.0 / sqrt(f2);
            for (int k = 0; k < 3; k++)
                out[k] *= f;
        }
    } else if (s->normalize == SL_NORMALIZE_ON) {
        /* Mesa normalizes with DP3, RSQ, MUL in float with denormals
         * flushed: a square below FLT_MIN counts 0 and a sum above FLT_MAX
         * is infinite.  So a normal shorter than about 1e-19 is scaled by
         * 1/sqrt(0) = inf (its zero components become 0 * inf = NaN), and
         * one longer than about 1e19 by 0.  Measured, and followed here:
         * the lab never hands GL such normals, the hard cases do. */
        double q = 0.0;
        for (int k = 0; k < 3; k++) {
            double sq = out[k] * out[k];
            if (sq >= FLT_MIN)
                q += sq;
        }
        double f = q > FLT_MAX ? 0.0 : q == 0.0 ? INFINITY : 1.0 / sqrt(q);
        for (int k = 0; k < 3; k++)
            out[k] *= f;
    }
}

void sl_reference_eye_normal(const sl_scene *s, const double m[16], const float n[3],
                             double out[3])
{
    double nd[3];
    for (int k = 0; k < 3; k++) {
        /* llvmpipe runs the vertex shader with denormals flushed to zero. */
        nd[k] = fabsf(n[k]) < FLT_MIN ? 0.0 : (double)n[k];
    }
    eye_normal_d(s, m, nd, out);
}

static double clamp01(double x)
{
    /* A NaN colour comes out of llvmpipe's clamp as 1 (measured: see
     * test_mesa_vertex.hard_light_at_vertex); the spec leaves it open. */
    if (isnan(x))
        return 1.0;
    if (x < 0.0)
        return 0.0;
    return x < 1.0 ? x : 1.0;
}

uint8_t sl_reference_to_u8(double c)
{
    return (uint8_t)floor(clamp01(c) * 255.0 + 0.5);
}

/* The material with color material's substitution made (spec 2.14.3). */
typedef struct mat_d {
    double ambient[4], diffuse[4], specular[4], emission[4], shininess;
} mat_d;

static void material_of(const sl_scene *s, mat_d *m)
{
    for (int k = 0; k < 4; k++) {
        m->ambient[k] = s->material.ambient[k];
        m->diffuse[k] = s->material.diffuse[k];
        m->specular[k] = s->material.specular[k];
        m->emission[k] = s->material.emission[k];
    }
    m->shininess = s->material.shininess;
    for (int k = 0; k < 4; k++) {
        double c = s->color[k];
        switch (s->color_material) {
        case SL_CM_AMBIENT: m->ambient[k] = c; break;
        case SL_CM_DIFFUSE: m->diffuse[k] = c; break;
        case SL_CM_AMBIENT_AND_DIFFUSE: m->ambient[k] = m->diffuse[k] = c; break;
        case SL_CM_SPECULAR: m->specular[k] = c; break;
        case SL_CM_EMISSION: m->emission[k] = c; break;
        default: break;
        }
    }
}

/* cos(cutoff) as the specification means it: exact where the cosine is
 * rational (0, 60 and 90 degrees), so that a point exactly on such a cone's
 * edge is inside it (spec 2.14.1: the spot factor is 0 only where
 * PV.s < cos(cutoff)).  cos(M_PI / 2) in double is 6.1e-17, not 0. */
static double cos_cutoff_exact(float cutoff)
{
    if (cutoff == 0.0f)
        return 1.0;
    if (cutoff == 60.0f)
        return 0.5;
    if (cutoff == 90.0f)
        return 0.0;
    return cos(cutoff * M_PI / 180.0);
}

/* cos(cutoff) as Mesa 22.3 stores it (main/light.c): cosf of the angle in
 * radians rounded to float, negative values raised to 0, so cosf(90
 * degrees) = -4.4e-8 becomes 0. */
static double cos_cutoff_mesa(float cutoff)
{
    float c = cosf((float)(cutoff * M_PI / 180.0));
    return c < 0.0f ? 0.0 : (double)c;
}

/* True when Mesa's vertex program multiplies this light by an attenuation
 * term (ffvertex_prog.c's calculate_light_attenuation returns one): every
 * spotlight, directional ones included, and a positional light whose
 * coefficients are not GL's (1, 0, 0). */
static bool mesa_has_attenuation(const sl_light *L)
{
    return L->spot_cutoff != 180.0f ||
           (L->position[3] != 0.0f &&
            (L->attenuation[0] != 1.0f || L->attenuation[1] != 0.0f || L->attenuation[2] != 0.0f));
}

/* The spot factor of spec 2.14.1 for a light whose unit direction from
 * the vertex is l: 1 for cutoff 180, else (-l.s)^e inside the cone and 0
 * outside, for every light, directional ones too (w = 0 gives l the
 * light's own direction, the same at every vertex).  With the spot-edge
 * departure, Mesa's test: -l.s > cos(cutoff) strictly, against its float
 * cosine. */
static double spot_factor(const sl_light *L, const double l[3], unsigned departures)
{
    if (L->spot_cutoff == 180.0f)
        return 1.0;
    double sd[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
    sl_dvec3_normalize(sd);
    double cosine = -dot3(l, sd);
    /* A NaN direction (a positional light at the vertex itself) stays NaN
     * through Mesa's product, and through this one. */
    if (isnan(cosine))
        return NAN;
    bool inside = (departures & SL_DEPARTURE_SPOT_EDGE)
                      ? cosine > cos_cutoff_mesa(L->spot_cutoff)
                      : cosine >= cos_cutoff_exact(L->spot_cutoff);
    /* Inside a cone of at most 90 degrees -l.s >= 0; pow(0, 0) = 1 is the
     * limit of x^0 from inside the cone at its 90 degree edge. */
    return inside ? pow(fmax(cosine, 0.0), L->spot_exponent) : 0.0;
}

/* A double as float holds it: past FLT_MAX it is an infinity of its
 * sign (NaN stays NaN). */
static double float_range(double x)
{
    return fabs(x) > FLT_MAX ? copysign(INFINITY, x) : x;
}

/* Below float's normal range, 0: llvmpipe flushes denormals. */
static double float_flush(double x)
{
    return fabs(x) < FLT_MIN ? 0.0 : x;
}

/* One light's contribution (rgb), added into c. */
static void add_light(const sl_light *L, const mat_d *m, bool local_viewer, const double P[3],
                      const double n[3], unsigned departures, double c[3])
{
    double l[3], att = 1.0;
    if (L->position[3] != 0.0f) {
        double w = L->position[3];
        for (int k = 0; k < 3; k++)
            l[k] = L->position[k] / w - P[k];
        double d = sqrt(dot3(l, l));
        bool attenuated =
            L->attenuation[0] != 1.0f || L->attenuation[1] != 0.0f || L->attenuation[2] != 0.0f;
        if (d == 0.0) {
            /* q = 0: the spec gives the light no direction.  Mesa's
             * normalize of the zero vector gives NaN, which LIT's max and
             * compare turn into no diffuse and no specular, and an
             * attenuation 1/(k0 + k1 0*inf + ...) of NaN; the reference
             * does the same (measured: test_mesa_vertex.hard_light_at_vertex). */
            l[0] = l[1] = l[2] = NAN;
            if (attenuated)
                att = NAN;
        } else {
            sl_dvec3_normalize(l);
            /* Spec 2.14.1: positional lights only; (1, 0, 0) gives 1. */
            att = 1.0 / (L->attenuation[0] + L->attenuation[1] * d + L->attenuation[2] * d * d);
        }
    } else {
        for (int k = 0; k < 3; k++)
            l[k] = L->position[k];
        if (!sl_dvec3_normalize(l))
            l[0] = l[1] = l[2] = 0.0;
    }
    att *= spot_factor(L, l, departures);
    double ndl = dot3(n, l);
    double h[3];
    if (local_viewer) {
        double e[3] = {P[0], P[1], P[2]};
        sl_dvec3_normalize(e);
        for (int k = 0; k < 3; k++)
            h[k] = l[k] - e[k];
    } else {
        h[0] = l[0];
        h[1] = l[1];
        h[2] = l[2] + 1.0;
    }
    sl_dvec3_normalize(h);
    double ndh = dot3(n, h);
    double spec = 0.0;
    /* The spec's f_i: no specular where n.l <= 0. */
    if (ndl > 0.0) {
        if (m->shininess != 0.0)
            spec = pow(fmax(ndh, 0.0), fmin(m->shininess, 128.0));
        else if ((departures & SL_DEPARTURE_SHININESS_0) && mesa_has_attenuation(L))
            /* Mesa's shininess-0 program replicates n.l into every
             * component of LIT's operand, exponent slot included, when
             * it multiplies by an attenuation: (n.l)^(n.l). */
            spec = pow(ndl, ndl);
        else
            spec = 1.0; /* (n.h)^0 = 1 wherever n.l > 0 */
    }
    double diff = fmax(ndl, 0.0);
    if (departures & SL_DEPARTURE_FLOAT_OVERFLOW) {
        /* Mesa's order, in float's range: LIT's (1, diffuse, specular)
         * times the attenuation, then each times its light-material
         * product and added to the colour.  A normal longer than 1 (no
         * GL_NORMALIZE under a scale) can take (n.h)^s past FLT_MAX, as
         * can that times a large attenuation (1/k0 for a small k0): float
         * gives infinity there, and infinity times a zero factor (a
         * specular colour channel of 0, a spot factor of 0, an
         * attenuation below float's normal range, which llvmpipe
         * flushes) or plus minus infinity is NaN, which clamps to 1. */
        double a = float_flush(att), lit_y = float_range(diff * a);
        double lit_z = float_range(float_range(spec) * a);
        for (int k = 0; k < 3; k++) {
            double t = float_range(c[k] + float_range(a * (L->ambient[k] * m->ambient[k])));
            t = float_range(t + float_range(lit_y * (L->diffuse[k] * m->diffuse[k])));
            c[k] = float_range(t + float_range(lit_z * (L->specular[k] * m->specular[k])));
        }
        return;
    }
    for (int k = 0; k < 3; k++)
        c[k] += att * (L->ambient[k] * m->ambient[k] + diff * L->diffuse[k] * m->diffuse[k] +
                       spec * L->specular[k] * m->specular[k]);
}

void sl_reference_vertex_color_driver(const sl_scene *s, const double pos[3], const double n_in[3],
                                      bool back, unsigned departures, double out[4])
{
    if (!s->lighting) {
        for (int k = 0; k < 4; k++)
            out[k] = clamp01(s->color[k]);
        return;
    }
    mat_d m;
    material_of(s, &m);
    double n[3] = {n_in[0], n_in[1], n_in[2]};
    if (back && s->two_side)
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    double c[3];
    for (int k = 0; k < 3; k++)
        c[k] = m.emission[k] + s->model_ambient[k] * m.ambient[k];
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (s->lights[i].enabled)
            add_light(&s->lights[i], &m, s->local_viewer, pos, n, departures, c);
    for (int k = 0; k < 3; k++)
        out[k] = clamp01(c[k]);
    out[3] = clamp01(m.diffuse[3]);
}

void sl_reference_vertex_color(const sl_scene *s, const double pos[3], const double n[3], bool back,
                               double out[4])
{
    sl_reference_vertex_color_driver(s, pos, n, back, 0u, out);
}

/* --- the driver's departures ------------------------------------------- */

static const struct {
    unsigned bit;
    const char *name, *sentence;
} departures[] = {
    {SL_DEPARTURE_SHININESS_0, "shininess-0-attenuated",
     "Mesa gives shininess 0 with an attenuated or spot light (n.l)^(n.l), the spec 1: "
     "the driver's error, not the shading's"},
    {SL_DEPARTURE_FLOAT_OVERFLOW, "float-overflow",
     "Mesa's float (n.h)^s overflows for a normal longer than 1, and inf * 0 shows white: "
     "the driver's float range, not the shading's"},
    {SL_DEPARTURE_SPOT_EDGE, "spot-cone-edge",
     "Mesa leaves points exactly on a spot cone's edge dark, the spec lights them: "
     "the driver's error, not the shading's"},
};

const char *sl_departure_name(unsigned departure)
{
    for (size_t i = 0; i < sizeof departures / sizeof departures[0]; i++)
        if (departures[i].bit == departure)
            return departures[i].name;
    return NULL;
}

const char *sl_departure_sentence(unsigned departure)
{
    for (size_t i = 0; i < sizeof departures / sizeof departures[0]; i++)
        if (departures[i].bit == departure)
            return departures[i].sentence;
    return NULL;
}

/* True when some colour channel of light * material specular is not 0:
 * the only way the specular factor reaches the picture. */
static bool has_specular(const sl_scene *s, const sl_light *L)
{
    for (int k = 0; k < 3; k++) {
        double ms = s->color_material == SL_CM_SPECULAR ? s->color[k] : s->material.specular[k];
        if (L->specular[k] * ms != 0.0)
            return true;
    }
    return false;
}

/* The longest eye-space normal the sphere hands GL under the scene's
 * scale: the unit normal n becomes S^-1 n (rotations keep lengths), at
 * most 1 / min|s_i| long; GL_RESCALE_NORMAL multiplies that by |s_z| (the
 * third row of the inverse modelview is R's third row over s_z);
 * GL_NORMALIZE makes it 1. */
static double longest_normal(const sl_scene *s)
{
    if (s->normalize == SL_NORMALIZE_ON)
        return 1.0;
    double lo = fmin(fabs(s->scale[0]), fmin(fabs(s->scale[1]), fabs(s->scale[2])));
    double len = 1.0 / lo;
    if (s->normalize == SL_NORMALIZE_RESCALE)
        len *= fabs(s->scale[2]);
    return len;
}

/* The largest attenuation a light can give a point of the sphere: 1 for a
 * directional light, else 1 / (k0 + k1 d + k2 d^2) at the least distance
 * d the light can be from the (scaled) sphere, |P| - the largest scale
 * factor, at least 0.  The spot factor is at most 1. */
static double largest_attenuation(const sl_scene *s, const sl_light *L)
{
    if (L->position[3] == 0.0f)
        return 1.0;
    double p[3] = {L->position[0] / L->position[3], L->position[1] / L->position[3],
                   L->position[2] / L->position[3]};
    double reach = fmax(fabs(s->scale[0]), fmax(fabs(s->scale[1]), fabs(s->scale[2])));
    double d = fmax(sqrt(dot3(p, p)) - reach, 0.0);
    double den = L->attenuation[0] + L->attenuation[1] * d + L->attenuation[2] * d * d;
    return den > 0.0 ? 1.0 / den : INFINITY;
}

unsigned sl_reference_departures(const sl_scene *s)
{
    if (!s->lighting || s->object != SL_OBJECT_SPHERE)
        return 0u;
    unsigned hit = 0u;
    /* n.h reaches |n| near the highlight: the specular factor reaches
     * |n|^s, and LIT's result is multiplied by the attenuation. */
    double spec_log = s->material.shininess > 0.0f
                          ? s->material.shininess * log(longest_normal(s))
                          : 0.0;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (s->lights[i].enabled &&
            spec_log + log(largest_attenuation(s, &s->lights[i])) > log(FLT_MAX))
            hit |= SL_DEPARTURE_FLOAT_OVERFLOW;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *L = &s->lights[i];
        if (!L->enabled)
            continue;
        if (s->material.shininess == 0.0f && mesa_has_attenuation(L) && has_specular(s, L))
            hit |= SL_DEPARTURE_SHININESS_0;
        /* A directional spot has one -l.s for the whole sphere: on the
         * cone's edge, the picture is lit by the spec and dark in Mesa.
         * Within 1e-6 of it float may fall on either side.  A positional
         * spot's edge is a curve that no pixel centre meets in practice,
         * so it is not named. */
        if (L->spot_cutoff != 180.0f && L->position[3] == 0.0f) {
            double l[3] = {L->position[0], L->position[1], L->position[2]};
            double sd[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
            if (sl_dvec3_normalize(l) && sl_dvec3_normalize(sd) &&
                fabs(-dot3(l, sd) - cos_cutoff_exact(L->spot_cutoff)) <= 1e-6)
                hit |= SL_DEPARTURE_SPOT_EDGE;
        }
    }
    return hit;
}

const char *sl_reference_departure(const sl_scene *s)
{
    unsigned hit = sl_reference_departures(s);
    return hit ? sl_departure_sentence(hit & -hit) : NULL;
}

const char *sl_reference_departure_name(const sl_scene *s)
{
    unsigned hit = sl_reference_departures(s);
    return hit ? sl_departure_name(hit & -hit) : NULL;
}

bool sl_reference_supports(const sl_scene *s)
{
    return s->object == SL_OBJECT_SPHERE && s->scale[0] != 0.0f && s->scale[1] != 0.0f &&
           s->scale[2] != 0.0f;
}

/* The cut-open sphere's plane (render.c): GL keeps the points where
 * -z >= 0 in the coordinates after the rotations and before the scale,
 * so an object point u is kept when -(scale_z u_z) >= 0. */
static bool kept_by_clip(const sl_scene *s, const double u[3])
{
    return !s->clip || -(s->scale[2] * u[2]) >= 0.0;
}

bool sl_reference_image(const sl_scene *s, double rot_x, double rot_y, int w, int h,
                        sl_image *out, uint8_t *coverage, char *err, size_t errlen)
{
    const sl_camera home = {SL_PROJ_ORTHO, 0.0f, 0.0f};
    return sl_reference_image_camera(s, &home, rot_x, rot_y, w, h, out, coverage, err, errlen);
}

bool sl_reference_image_camera(const sl_scene *s, const sl_camera *cam, double rot_x, double rot_y,
                               int w, int h, sl_image *out, uint8_t *coverage, char *err,
                               size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (s->object != SL_OBJECT_SPHERE) {
        snprintf(err, errlen, "scene '%s' shows no sphere: the reference needs the sphere",
                 s->name);
        return false;
    }
    double m[16], inv[9], det;
    sl_reference_modelview_camera(cam, rot_x, rot_y, s->scale, m);
    if (!inverse3(m, inv, &det)) {
        snprintf(err, errlen, "scale %g,%g,%g is singular: expected no zero component",
                 (double)s->scale[0], (double)s->scale[1], (double)s->scale[2]);
        return false;
    }
    if (!sl_image_alloc(out, w, h, err, errlen))
        return false;
    sl_scene es;
    sl_reference_eye_scene(s, cam, rot_x, rot_y, &es);
    /* The viewport's window on the near plane (glFrustum) or the view
     * volume's sides (glOrtho): camera.h's numbers, which the renderer
     * hands GL. */
    double o[6];
    sl_camera_projection(cam, w, h, o);
    const bool persp = cam->projection == SL_PROJ_PERSPECTIVE;
    /* Object space is inv * (eye - t), t the modelview's translation. */
    const double t[3] = {m[12], m[13], m[14]};
    double dir[3], o0[3];
    for (int k = 0; k < 3; k++) {
        /* Ortho: every ray is (0,0,-1) in eye space; perspective: each
         * starts at the eye, (0,0,0). */
        dir[k] = -inv[6 + k];
        o0[k] = -(inv[k] * t[0] + inv[3 + k] * t[1] + inv[6 + k] * t[2]);
    }
    /* A mirroring scale makes GL see the outside as back faces. */
    const bool mirrored = det < 0.0;
    for (int row = 0; row < h; row++) {
        double y = o[3] - (row + 0.5) * (o[3] - o[2]) / h;
        for (int col = 0; col < w; col++) {
            double x = o[0] + (col + 0.5) * (o[1] - o[0]) / w;
            size_t at = (size_t)row * (size_t)w + (size_t)col;
            double org[3], d[3];
            for (int k = 0; k < 3; k++) {
                if (persp) {
                    /* Through (x, y, -near) on the near plane. */
                    org[k] = o0[k];
                    d[k] = inv[k] * x + inv[3 + k] * y - inv[6 + k] * o[4];
                } else {
                    org[k] = o0[k] + inv[k] * x + inv[3 + k] * y;
                    d[k] = dir[k];
                }
            }
            double qa = dot3(d, d), qb = 2.0 * dot3(org, d), qc = dot3(org, org) - 1.0;
            double disc = qb * qb - 4.0 * qa * qc;
            double u[3];
            bool hit = false, inside = false;
            if (disc > 0.0) {
                /* The nearer root faces the viewer; where the clip plane
                 * removes it, the farther one is the inside, seen. */
                double sq = sqrt(disc);
                for (int r = 0; r < 2 && !hit; r++) {
                    double tr = (-qb + (r ? sq : -sq)) / (2.0 * qa);
                    for (int k = 0; k < 3; k++)
                        u[k] = org[k] + tr * d[k];
                    if (kept_by_clip(s, u)) {
                        hit = true;
                        inside = r == 1;
                    }
                }
            }
            if (coverage)
                coverage[at] = hit;
            if (!hit)
                continue;
            double p[3], n[3], c[4];
            for (int k = 0; k < 3; k++)
                p[k] = m[k] * u[0] + m[4 + k] * u[1] + m[8 + k] * u[2] + m[12 + k];
            /* The sphere's normal is the point itself (mesh.h). */
            eye_normal_d(s, m, u, n);
            sl_reference_vertex_color(&es, p, n, mirrored != inside, c);
            uint8_t *px = out->pixels + 3 * at;
            for (int k = 0; k < 3; k++)
                px[k] = sl_reference_to_u8(c[k]);
        }
    }
    return true;
}

/* True when every pixel within the margin of (x, y) is covered in both
 * masks (outside the image counts as uncovered). */
static bool interior_at(const uint8_t *ca, const uint8_t *cb, int w, int h, int x, int y)
{
    const int r = SL_ERROR_INTERIOR_MARGIN;
    if (x < r || y < r || x >= w - r || y >= h - r)
        return false;
    for (int dy = -r; dy <= r; dy++)
        for (int dx = -r; dx <= r; dx++) {
            size_t at = (size_t)(y + dy) * (size_t)w + (size_t)(x + dx);
            if (!ca[at] || !cb[at])
                return false;
        }
    return true;
}

bool sl_error_measure(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                      const uint8_t *ref_cov, sl_error_figures *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (img->width != ref->width || img->height != ref->height) {
        snprintf(err, errlen, "image is %dx%d and the reference %dx%d: expected the same size",
                 img->width, img->height, ref->width, ref->height);
        return false;
    }
    const int w = img->width, h = img->height;
    double sum = 0.0, isum = 0.0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t at = (size_t)y * (size_t)w + (size_t)x;
            bool inner = interior_at(img_cov, ref_cov, w, h, x, y);
            if (!img_cov[at] != !ref_cov[at])
                out->silhouette_px++;
            if (ref_cov[at])
                out->covered_px++;
            if (inner)
                out->interior_px++;
            for (int k = 0; k < 3; k++) {
                int d = abs((int)img->pixels[3 * at + k] - (int)ref->pixels[3 * at + k]);
                sum += (double)d * d;
                if (d > out->max)
                    out->max = d;
                if (inner) {
                    isum += (double)d * d;
                    if (d > out->interior_max)
                        out->interior_max = d;
                }
            }
        }
    double n = 3.0 * (double)w * (double)h;
    out->rmse = n > 0 ? sqrt(sum / n) : 0.0;
    out->interior_rmse = out->interior_px ? sqrt(isum / (3.0 * (double)out->interior_px)) : 0.0;
    out->psnr = out->rmse > 0.0 ? 20.0 * log10(255.0 / out->rmse) : INFINITY;
    return true;
}

const uint8_t sl_heat_coverage_rgb[3] = {0, 255, 255};

void sl_heat_color(int levels, uint8_t rgb[3])
{
    double t = (double)levels / SL_HEAT_SCALE_LEVELS;
    if (t > 1.0)
        t = 1.0;
    if (t < 0.0)
        t = 0.0;
    /* "hot": red rises over the first third, green the second, blue the
     * last, so brightness grows with the error in print and on screen. */
    double c[3] = {3.0 * t, 3.0 * t - 1.0, 3.0 * t - 2.0};
    for (int k = 0; k < 3; k++)
        rgb[k] = sl_reference_to_u8(c[k]);
}

bool sl_heat_map(const sl_image *img, const uint8_t *img_cov, const sl_image *ref,
                 const uint8_t *ref_cov, sl_image *out, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (img->width != ref->width || img->height != ref->height) {
        snprintf(err, errlen, "image is %dx%d and the reference %dx%d: expected the same size",
                 img->width, img->height, ref->width, ref->height);
        return false;
    }
    if (!sl_image_alloc(out, img->width, img->height, err, errlen))
        return false;
    const int w = img->width, h = img->height;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t at = (size_t)y * (size_t)w + (size_t)x;
            uint8_t *px = out->pixels + 3 * at;
            if (!img_cov[at] != !ref_cov[at]) {
                memcpy(px, sl_heat_coverage_rgb, 3);
                continue;
            }
            if (!ref_cov[at])
                continue;
            int d = 0;
            for (int k = 0; k < 3; k++) {
                int e = abs((int)img->pixels[3 * at + k] - (int)ref->pixels[3 * at + k]);
                if (e > d)
                    d = e;
            }
            sl_heat_color(d, px);
        }
    /* The scale bar on the right edge, 0 at the bottom. */
    int bar = w >= 4 * SL_HEAT_BAR_PX ? SL_HEAT_BAR_PX : 0;
    for (int y = 0; y < h && bar; y++) {
        double level = (double)(h - 1 - y) / (h > 1 ? h - 1 : 1) * SL_HEAT_SCALE_LEVELS;
        int li = (int)floor(level + 0.5);
        int prev = (int)floor((double)(h - y) / (h > 1 ? h - 1 : 1) * SL_HEAT_SCALE_LEVELS + 0.5);
        bool tick = y > 0 && li / 32 != prev / 32;
        for (int x = w - bar; x < w; x++) {
            uint8_t *px = out->pixels + 3 * ((size_t)y * (size_t)w + (size_t)x);
            if (tick && x < w - bar / 2) {
                px[0] = px[1] = px[2] = 255;
                continue;
            }
            sl_heat_color(li, px);
        }
    }
    return true;
}
