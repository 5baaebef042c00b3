/* reference.c - GL's lighting equation in double, the per-pixel reference
 * image, error figures and the heat map (see reference.h).  Independent of
 * render.c on purpose: it re-derives everything from the spec and from
 * what Mesa was measured to do, so the two can check each other.  Over 500
 * lines: the equation and the image (its fast form and the plain one it is
 * held to) share the spec's edge cases; the error figures and heat map
 * are error_map.c. */
#include "core/light/reference.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/light/row_pool.h"
#include "core/math/pow_lanes.h"
#include "core/math/simd.h"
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

/* GL_NORMALIZE as Mesa does it: DP3, RSQ, MUL in float with denormals
 * flushed: a square below FLT_MIN counts 0 and a sum above FLT_MAX is
 * infinite.  So a normal shorter than about 1e-19 is scaled by 1/sqrt(0)
 * = inf (its zero components become 0 * inf = NaN), and one longer than
 * about 1e19 by 0.  Measured, and followed here: the lab never hands GL
 * such normals, the hard cases do. */
static void normalize_like_mesa(double out[3])
{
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
        normalize_like_mesa(out);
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

/* The material a face is lit with: GL lights a back face as a back face
 * (its GL_BACK material, the reversed normal) only with two-sided
 * lighting. */
static void material_of(const sl_scene *s, bool back, mat_d *m)
{
    const sl_material *f = back && s->two_side && s->back_own ? &s->back : &s->material;
    for (int k = 0; k < 4; k++) {
        m->ambient[k] = f->ambient[k];
        m->diffuse[k] = f->diffuse[k];
        m->specular[k] = f->specular[k];
        m->emission[k] = f->emission[k];
    }
    m->shininess = f->shininess;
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
    material_of(s, back, &m);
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

/* Where the ray org + t d meets the unit sphere (qa t^2 + qb t + qc = 0,
 * sq the square root of its positive discriminant) into u: the nearer
 * root faces the viewer; where the clip plane removes it, the farther one
 * is the inside, seen (*inside).  False when the clip removes both.  Both
 * images call it, so they find the same points. */
static inline bool sphere_hit(const sl_scene *s, const double org[3], const double d[3],
                              double qa, double qb, double sq, double u[3], bool *inside)
{
    for (int r = 0; r < 2; r++) {
        double tr = (-qb + (r ? sq : -sq)) / (2.0 * qa);
        for (int k = 0; k < 3; k++)
            u[k] = org[k] + tr * d[k];
        if (kept_by_clip(s, u)) {
            *inside = r == 1;
            return true;
        }
    }
    return false;
}


/* --- the image, fast ----------------------------------------------------
 * The same arithmetic as the plain image below, operation for operation
 * (C11 with no FMA contraction evaluates it to the same bits), with what
 * does not change per pixel done once per frame: the inverse modelview
 * (eye_normal_d inverts it per call), the material, each light's
 * position over w, unit direction, spot cosine and, for a directional
 * light and a distant viewer, its half vector and spot factor.  Rows go
 * over the disc's span only, and over the row pool's threads.  Two
 * shortcuts that give the same bytes: x^1 is x and x^0 is 1, so pow is
 * not called for them; where every specular product is 0 and n.h <= 1,
 * (n.h)^s is finite and the term is 0 whatever its value, so it is not
 * computed.  A third that gives the same bytes: the specular power in
 * SIMD lanes, with an error bound, and pow only for the lanes whose byte
 * the bound cannot settle (fast_batch_recheck).  The test holds the two
 * images to the same bytes (reference.fast_image_is_the_plain_image). */

/* fmax(x, 0.0) for the bytes: NaN gives 0; a zero's sign may differ from
 * fmax's, and never reaches a byte (it is added to, or multiplies, a
 * colour). */
static inline double pos0(double x)
{
    return x > 0.0 ? x : 0.0;
}

/* sl_reference_to_u8: clamp01 then floor(c * 255 + 0.5), whose argument
 * is in [0.5, 255.5], where truncation is floor (and needs no libm call
 * without SSE4.1's roundsd). */
static inline uint8_t fast_u8(double c)
{
    double x = isnan(c) ? 1.0 : c < 0.0 ? 0.0 : c < 1.0 ? c : 1.0;
    return (uint8_t)(int)(x * 255.0 + 0.5);
}

typedef struct fast_light {
    bool positional, attenuated, spot;
    /* No specular product: 0 or 1, in the lanes' width (a bool's byte in
     * a loop of int64 lanes kept GCC from making it SIMD). */
    int64_t spec_zero;
    double lp[3];        /* position / w */
    double k0, k1, k2;   /* attenuation */
    double l[3], att;    /* directional: unit direction, spot factor */
    double h[3];         /* directional, distant viewer: the unit half vector */
    double sd[3];        /* unit spot direction */
    double cos_cut, spot_exp;
    double amb[3], ld[3], ls[3];
    /* For the specular certificate: |att| (directional), and the sums
     * over the channels of |amb|, |ld md| and |ls ms| (the material's). */
    double att_abs, amb_mag, ldmd_mag, lsms_mag;
} fast_light;

typedef struct fast_frame {
    const sl_scene *s;
    int w, h;
    bool bottom_up, persp, mirrored;
    double m[16], inv[9], o[6], dir[3], o0[3];
    const double *xs; /* each column's x */
    double rescale_f;
    bool rescale;
    /* lighting */
    bool lighting, two_side, local_viewer;
    uint8_t unlit[3];
    double base[3], md[3], ms[3], shin;
    bool shin_zero;
    fast_light lights[SL_MAX_LIGHTS];
    int n_lights;
    bool vector_lights; /* every light directional, the viewer distant */
    /* Some lane's specular can come from sl_pow_lanes and reach a byte:
     * vector lights, a shininess other than 0 and 1, a light with a
     * specular product (with none, 0 (n.h)^s is 0 whatever the power). */
    bool may_approx;
    uint8_t *rgb, *cov, *rgba; /* sl_reference_bufs' */
    /* Each row's span (fast_span: c0, c1), and the rectangle they reach:
     * columns [cols[0], cols[1]) of rows [rows[0], rows[1]). */
    const int *spans;
    int cols[2], rows[2];
} fast_frame;

static void fast_light_init(const fast_frame *f, const sl_light *L, const mat_d *m,
                            fast_light *fl)
{
    memset(fl, 0, sizeof *fl);
    fl->positional = L->position[3] != 0.0f;
    fl->attenuated =
        L->attenuation[0] != 1.0f || L->attenuation[1] != 0.0f || L->attenuation[2] != 0.0f;
    fl->k0 = L->attenuation[0];
    fl->k1 = L->attenuation[1];
    fl->k2 = L->attenuation[2];
    fl->spot = L->spot_cutoff != 180.0f;
    if (fl->spot) {
        double sd[3] = {L->spot_direction[0], L->spot_direction[1], L->spot_direction[2]};
        sl_dvec3_normalize(sd);
        memcpy(fl->sd, sd, sizeof sd);
        fl->cos_cut = cos_cutoff_exact(L->spot_cutoff);
        fl->spot_exp = L->spot_exponent;
    }
    fl->spec_zero = 1;
    for (int k = 0; k < 3; k++) {
        fl->amb[k] = L->ambient[k] * m->ambient[k];
        fl->ld[k] = L->diffuse[k];
        fl->ls[k] = L->specular[k];
        if (L->specular[k] * m->specular[k] != 0.0)
            fl->spec_zero = 0;
        fl->amb_mag += fabs(fl->amb[k]);
        fl->ldmd_mag += fabs(fl->ld[k] * m->diffuse[k]);
        fl->lsms_mag += fabs(fl->ls[k] * m->specular[k]);
    }
    if (fl->positional) {
        double w = L->position[3];
        for (int k = 0; k < 3; k++)
            fl->lp[k] = L->position[k] / w;
        return;
    }
    for (int k = 0; k < 3; k++)
        fl->l[k] = L->position[k];
    if (!sl_dvec3_normalize(fl->l))
        fl->l[0] = fl->l[1] = fl->l[2] = 0.0;
    fl->att = 1.0 * spot_factor(L, fl->l, 0u);
    fl->att_abs = fabs(fl->att);
    if (!f->local_viewer) {
        fl->h[0] = fl->l[0];
        fl->h[1] = fl->l[1];
        fl->h[2] = fl->l[2] + 1.0;
        sl_dvec3_normalize(fl->h);
    }
}

/* spot_factor (departures 0) with the light's unit direction and cosine
 * taken from the frame. */
static inline double fast_spot(const fast_light *fl, const double l[3])
{
    if (!fl->spot)
        return 1.0;
    double cosine = -dot3(l, fl->sd);
    if (isnan(cosine))
        return NAN;
    if (!(cosine >= fl->cos_cut))
        return 0.0;
    if (fl->spot_exp == 0.0)
        return 1.0;
    return fl->spot_exp == 1.0 ? pos0(cosine) : pow(pos0(cosine), fl->spot_exp);
}

/* sl_reference_vertex_color (departures 0) at eye point P with normal n. */
static void fast_color(const fast_frame *f, const double P[3], const double n_in[3], bool back,
                       uint8_t px[3])
{
    double n[3] = {n_in[0], n_in[1], n_in[2]};
    if (back && f->two_side)
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    double c[3] = {f->base[0], f->base[1], f->base[2]};
    double e[3];
    if (f->local_viewer) {
        e[0] = P[0];
        e[1] = P[1];
        e[2] = P[2];
        sl_dvec3_normalize(e);
    }
    for (int i = 0; i < f->n_lights; i++) {
        const fast_light *fl = &f->lights[i];
        double l[3], att = 1.0, h[3];
        if (fl->positional) {
            for (int k = 0; k < 3; k++)
                l[k] = fl->lp[k] - P[k];
            double d = sqrt(dot3(l, l));
            if (d == 0.0) {
                l[0] = l[1] = l[2] = NAN;
                if (fl->attenuated)
                    att = NAN;
            } else {
                sl_dvec3_normalize_inline(l);
                att = 1.0 / (fl->k0 + fl->k1 * d + fl->k2 * d * d);
            }
            att *= fast_spot(fl, l);
        } else {
            memcpy(l, fl->l, sizeof l);
            att = fl->att;
        }
        double ndl = dot3(n, l);
        if (f->local_viewer) {
            for (int k = 0; k < 3; k++)
                h[k] = l[k] - e[k];
            sl_dvec3_normalize_inline(h);
        } else if (fl->positional) {
            h[0] = l[0];
            h[1] = l[1];
            h[2] = l[2] + 1.0;
            sl_dvec3_normalize_inline(h);
        } else {
            memcpy(h, fl->h, sizeof h);
        }
        double spec = 0.0;
        if (ndl > 0.0) {
            if (f->shin_zero) {
                spec = 1.0;
            } else {
                double x = pos0(dot3(n, h));
                if (fl->spec_zero && x <= 1.0)
                    spec = 0.0;
                else
                    spec = f->shin == 1.0 ? x : pow(x, f->shin);
            }
        }
        double diff = pos0(ndl);
        for (int k = 0; k < 3; k++)
            c[k] += att * (fl->amb[k] + diff * fl->ld[k] * f->md[k] + spec * fl->ls[k] * f->ms[k]);
    }
    for (int k = 0; k < 3; k++)
        px[k] = fast_u8(c[k]);
}

/* The ray through pixel (col, row)'s centre: origin and direction in
 * object space, and its discriminant against the unit sphere. */
static inline double fast_ray(const fast_frame *f, int col, double y, double org[3], double d[3],
                              double *qa, double *qb)
{
    double x = f->xs[col];
    for (int k = 0; k < 3; k++) {
        if (f->persp) {
            org[k] = f->o0[k];
            d[k] = f->inv[k] * x + f->inv[3 + k] * y - f->inv[6 + k] * f->o[4];
        } else {
            org[k] = f->o0[k] + f->inv[k] * x + f->inv[3 + k] * y;
            d[k] = f->dir[k];
        }
    }
    *qa = dot3(d, d);
    *qb = 2.0 * dot3(org, d);
    double qc = dot3(org, org) - 1.0;
    return *qb * *qb - 4.0 * *qa * qc;
}

/* The columns [*c0, *c1) of a row that can meet the disc: the roots of
 * the discriminant, a quadratic in x along the row, two columns wider,
 * then widened while the pixel's own discriminant is still positive (so
 * rounding cannot lose a pixel). */
static void fast_span(const fast_frame *f, double y, int *c0, int *c1)
{
    const double *b = f->inv; /* d(origin or direction)/dx */
    double a[3], p[3];        /* the rest at x = 0 */
    double A, B, C;
    if (f->persp) {
        for (int k = 0; k < 3; k++) {
            a[k] = f->inv[3 + k] * y - f->inv[6 + k] * f->o[4];
            p[k] = f->o0[k];
        }
        double ob = dot3(p, b), oa = dot3(p, a), qc = dot3(p, p) - 1.0;
        A = 4.0 * (ob * ob - qc * dot3(b, b));
        B = 8.0 * (oa * ob - qc * dot3(a, b));
        C = 4.0 * (oa * oa - qc * dot3(a, a));
    } else {
        for (int k = 0; k < 3; k++)
            a[k] = f->o0[k] + f->inv[3 + k] * y;
        double qa = dot3(f->dir, f->dir), ad = dot3(a, f->dir), bd = dot3(b, f->dir);
        A = 4.0 * (bd * bd - qa * dot3(b, b));
        B = 8.0 * (ad * bd - qa * dot3(a, b));
        C = 4.0 * (ad * ad - qa * (dot3(a, a) - 1.0));
    }
    *c0 = 0;
    *c1 = f->w;
    if (!(A < 0.0) || !isfinite(B) || !isfinite(C))
        return; /* not a bounded span: every column */
    double D = B * B - 4.0 * A * C, xl, xr;
    /* The row's discriminant at its peak is below 0, or rounding from it:
     * only the columns by the peak can meet the sphere, and their own
     * discriminants (the batch's, and the plain image's) decide.  No
     * tolerance on D does: B and C come out of cancellations, and on a
     * row through the sphere's top D was -4.5e-13 while a pixel's own was
     * +2.8e-14 (reference_fast.the_row_that_grazes_the_sphere_keeps_its_pixel). */
    const bool grazing = D < 0.0;
    if (grazing) {
        xl = xr = -B / (2.0 * A);
    } else {
        double sq = sqrt(D);
        xl = (-B + sq) / (2.0 * A);
        xr = (-B - sq) / (2.0 * A);
    }
    double per_col = f->w / (f->o[1] - f->o[0]);
    double cl = (xl - f->o[0]) * per_col - 0.5, cr = (xr - f->o[0]) * per_col - 0.5;
    if (cl > cr) {
        double t = cl;
        cl = cr;
        cr = t;
    }
    cl = floor(cl) - 2.0;
    cr = ceil(cr) + 3.0;
    *c0 = cl < 0.0 ? 0 : cl > f->w ? f->w : (int)cl;
    *c1 = cr < 0.0 ? 0 : cr > f->w ? f->w : (int)cr;
    double org[3], d[3], qa, qb;
    if (grazing) {
        bool meets = false;
        for (int c = *c0; c < *c1 && !meets; c++)
            meets = fast_ray(f, c, y, org, d, &qa, &qb) > 0.0;
        if (!meets) {
            *c0 = *c1 = 0; /* the row passes the sphere by */
            return;
        }
    }
    while (*c0 > 0 && fast_ray(f, *c0 - 1, y, org, d, &qa, &qb) > 0.0)
        (*c0)--;
    if (*c1 < *c0)
        *c1 = *c0;
    while (*c1 < f->w && fast_ray(f, *c1, y, org, d, &qa, &qb) > 0.0)
        (*c1)++;
}

/* The rows in batches of columns, each stage a loop over the batch with
 * no branch the compiler cannot turn into a select, so it runs as SIMD
 * (4 doubles to an AVX2 register): every lane does the scalar form's
 * operations in the same order, and IEEE arithmetic in a vector lane
 * rounds as it does alone, so the bytes are the same (the test holds
 * them to the plain image).  Lanes off the sphere, and past the row's
 * span in its last batch, compute values that are never stored: the
 * stages always run FAST_BATCH lanes, a count the compiler knows.  No
 * vector pow gives libm's bits: the specular power is sl_pow_lanes',
 * whose error is bounded, and a lane whose byte that bound cannot settle
 * is lit again by fast_color, with pow (fast_batch_recheck). */
enum { FAST_BATCH = 64 };

typedef struct fast_batch {
    double u[3][FAST_BATCH], p[3][FAST_BATCH], n[3][FAST_BATCH], c[3][FAST_BATCH];
    double x[FAST_BATCH], spec[FAST_BATCH];
    int32_t bytes[3][FAST_BATCH];
    /* 64-bit flags: one lane of doubles each, so a loop has one width. */
    int64_t hit[FAST_BATCH], back[FAST_BATCH], need_pow[FAST_BATCH];
    /* Lanes whose specular came from sl_pow_lanes, and the bound on how
     * far that and the rounding after it can move their colour
     * (fast_batch_directional); lanes the bound cannot clear. */
    int64_t approx[FAST_BATCH], pow_now[FAST_BATCH], recheck[FAST_BATCH];
    double slack[FAST_BATCH];
} fast_batch;

/* Where each column's ray meets the sphere (sphere_hit per lane), its
 * eye point and eye normal (eye_normal_d with the frame's inverse). */
/* Lane j's ray (origin in u, direction in n, as the first stage leaves
 * them), its quadratic against the unit sphere and the square root of
 * the discriminant where it is positive (0 elsewhere); returns the
 * discriminant (fast_ray's). */
SL_SIMD_STAGE double batch_ray(const fast_batch *b, int j, double org[3], double d[3], double *qa,
                               double *qb, double *sq)
{
    for (int k = 0; k < 3; k++) {
        org[k] = b->u[k][j];
        d[k] = b->n[k][j];
    }
    *qa = dot3(d, d);
    *qb = 2.0 * dot3(org, d);
    double qc = dot3(org, org) - 1.0;
    double disc = *qb * *qb - 4.0 * *qa * qc;
    *sq = sqrt(disc > 0.0 ? disc : 0.0);
    return disc;
}

SL_SIMD_STAGE void fast_batch_geometry(const fast_frame *f, fast_batch *restrict b, int col0,
                                       double y)
{
    /* The frame's values in locals: the compiler cannot tell that the
     * batch's stores leave *f alone, and would not hoist the branches. */
    double inv[9], m[16], o0[3], dir[3];
    memcpy(inv, f->inv, sizeof inv);
    memcpy(m, f->m, sizeof m);
    memcpy(o0, f->o0, sizeof o0);
    memcpy(dir, f->dir, sizeof dir);
    const double *restrict xs = f->xs + col0;
    const double o4 = f->o[4], scale_z = f->s->scale[2];
    const int64_t clip = f->s->clip, mirrored = f->mirrored;
    /* The ray: origin and direction (fast_ray). */
    if (f->persp) {
        for (int j = 0; j < FAST_BATCH; j++)
            for (int k = 0; k < 3; k++) {
                b->u[k][j] = o0[k];
                b->n[k][j] = inv[k] * xs[j] + inv[3 + k] * y - inv[6 + k] * o4;
            }
    } else {
        for (int j = 0; j < FAST_BATCH; j++)
            for (int k = 0; k < 3; k++) {
                b->u[k][j] = o0[k] + inv[k] * xs[j] + inv[3 + k] * y;
                b->n[k][j] = dir[k];
            }
    }
    /* Where it meets the sphere (sphere_hit): the nearer root, and the
     * farther one only where a clip plane can remove the nearer (a
     * division saved per pixel otherwise). */
    if (!clip) {
        for (int j = 0; j < FAST_BATCH; j++) {
            double org[3], d[3], qa, qb, sq;
            double disc = batch_ray(b, j, org, d, &qa, &qb, &sq);
            double t0 = (-qb + -sq) / (2.0 * qa);
            b->hit[j] = disc > 0.0;
            b->back[j] = mirrored;
            for (int k = 0; k < 3; k++)
                b->u[k][j] = org[k] + t0 * d[k];
        }
    } else {
        for (int j = 0; j < FAST_BATCH; j++) {
            double org[3], d[3], qa, qb, sq;
            double disc = batch_ray(b, j, org, d, &qa, &qb, &sq);
            double t0 = (-qb + -sq) / (2.0 * qa), t1 = (-qb + sq) / (2.0 * qa);
            double u0[3], u1[3];
            for (int k = 0; k < 3; k++) {
                u0[k] = org[k] + t0 * d[k];
                u1[k] = org[k] + t1 * d[k];
            }
            /* Bitwise, not && and ||: no branch in the loop. */
            int64_t kept0 = -(scale_z * u0[2]) >= 0.0;
            int64_t kept1 = -(scale_z * u1[2]) >= 0.0;
            b->hit[j] = (disc > 0.0) & (kept0 | kept1);
            b->back[j] = mirrored ^ !kept0;
            for (int k = 0; k < 3; k++)
                b->u[k][j] = kept0 ? u0[k] : u1[k];
        }
    }
    /* The normal by the inverse (eye_normal_d), and the eye point where
     * the lighting reads it: positional lights and the local viewer
     * (fast_color); directional lights and a distant viewer never do, and
     * its 18 operations a lane were some 5% of the rows (one thread,
     * 1280x960, timed in turns). */
    for (int j = 0; j < FAST_BATCH; j++) {
        double u[3] = {b->u[0][j], b->u[1][j], b->u[2][j]};
        for (int k = 0; k < 3; k++)
            b->n[k][j] = u[0] * inv[k * 3 + 0] + u[1] * inv[k * 3 + 1] + u[2] * inv[k * 3 + 2];
    }
    if (f->lighting && !f->vector_lights)
        for (int j = 0; j < FAST_BATCH; j++) {
            double u[3] = {b->u[0][j], b->u[1][j], b->u[2][j]};
            for (int k = 0; k < 3; k++)
                b->p[k][j] = m[k] * u[0] + m[4 + k] * u[1] + m[8 + k] * u[2] + m[12 + k];
        }
    if (f->rescale) {
        const double g = f->rescale_f;
        for (int j = 0; j < FAST_BATCH; j++)
            for (int k = 0; k < 3; k++)
                b->n[k][j] *= g;
    } else if (f->s->normalize == SL_NORMALIZE_ON) {
        /* normalize_like_mesa as selects: adding the 0 of a skipped
         * square leaves the non-negative sum as it was. */
        for (int j = 0; j < FAST_BATCH; j++) {
            double q = 0.0;
            for (int k = 0; k < 3; k++) {
                double s2 = b->n[k][j] * b->n[k][j];
                q += s2 >= FLT_MIN ? s2 : 0.0;
            }
            double g = 1.0 / sqrt(q);
            g = q == 0.0 ? INFINITY : g;
            g = q > FLT_MAX ? 0.0 : g;
            for (int k = 0; k < 3; k++)
                b->n[k][j] *= g;
        }
    }
}

/* The power and its relative error bound.  The tests also build this
 * file with the power made worse on purpose (SL_REFERENCE_POW_SKEW) and
 * the bound grown to match, to show that the recheck settles every byte
 * the error moves, and (SL_REFERENCE_NO_RECHECK) that without it the
 * bytes differ. */
#ifdef SL_REFERENCE_POW_SKEW
#define FAST_POW(x, s) (sl_pow_lanes((x), (s)) * (1.0 + SL_REFERENCE_POW_SKEW))
#define FAST_POW_REL (SL_POW_LANES_REL + 2.0 * SL_REFERENCE_POW_SKEW)
#else
#define FAST_POW(x, s) sl_pow_lanes((x), (s))
#define FAST_POW_REL SL_POW_LANES_REL
#endif

/* The colour's rounding error, relative to the sum of its terms'
 * magnitudes: a few dozen roundings of 2^-53 at most (eight lights of
 * six operations), with ten times the room. */
#define FAST_ROUNDING_REL 1e-13

/* fast_color's lighting for directional lights and a distant viewer, a
 * loop per light over the lanes: l, h and the spot factor are the
 * frame's.  (n.h)^s is sl_pow_lanes' where x is in [2^-1022, 2], with
 * the lane's slack growing by the bound on what that moves the colour;
 * 0^s is 0 (s > 0), and pow is called for the rest. */
SL_SIMD_STAGE void fast_batch_directional(const fast_frame *f, fast_batch *b, int nb)
{
    const int64_t two_side = f->two_side;
    const double base[3] = {f->base[0], f->base[1], f->base[2]};
    const double base_mag = fabs(base[0]) + fabs(base[1]) + fabs(base[2]);
    for (int j = 0; j < FAST_BATCH; j++) {
        int64_t flip = b->back[j] & two_side;
        for (int k = 0; k < 3; k++) {
            b->n[k][j] = flip ? -b->n[k][j] : b->n[k][j];
            b->c[k][j] = base[k];
        }
        b->approx[j] = 0;
        b->slack[j] = base_mag * FAST_ROUNDING_REL;
    }
    for (int i = 0; i < f->n_lights; i++) {
        const fast_light *fl = &f->lights[i];
        const int64_t shin_zero = f->shin_zero, spec_zero = fl->spec_zero;
        const double l[3] = {fl->l[0], fl->l[1], fl->l[2]}, hv[3] = {fl->h[0], fl->h[1], fl->h[2]};
        for (int j = 0; j < FAST_BATCH; j++) {
            double n[3] = {b->n[0][j], b->n[1][j], b->n[2][j]};
            double ndl = dot3(n, l), x = pos0(dot3(n, hv));
            b->x[j] = x;
            /* Bitwise, not && and ||: no branch in the loop. */
            const int64_t lit = ndl > 0.0, low = x <= 1.0;
            b->need_pow[j] = lit & (shin_zero ^ 1) & ((spec_zero & low) ^ 1);
            b->pow_now[j] = 0;
            b->spec[j] = (lit & shin_zero) ? 1.0 : 0.0;
        }
        /* Apart: an OR reduction in the loop above kept it from SIMD. */
        int64_t any_need = 0;
        for (int j = 0; j < FAST_BATCH && !any_need; j++)
            any_need = b->need_pow[j];
        if (f->shin == 1.0 && !f->shin_zero) {
            for (int j = 0; j < FAST_BATCH; j++)
                b->spec[j] = b->need_pow[j] ? b->x[j] : b->spec[j];
        } else if (!f->shin_zero && any_need) {
            const double sh = f->shin;
            /* sl_pow_lanes' domain: GL's shininess range (the scene's
             * validation keeps it there; a caller that did not gets pow). */
            const int64_t in_domain = sh > 0.0 && sh <= 128.0;
            int64_t any_exact = 0;
            for (int j = 0; j < FAST_BATCH; j++) {
                const double x = b->x[j];
                const int64_t need = b->need_pow[j];
                const int64_t lanes = need & in_domain & (x >= 0x1p-1022) & (x <= 2.0);
                const double v = FAST_POW(lanes ? x : 1.0, sh);
                /* 0^s is 0 for s > 0. */
                const int64_t zero = need & in_domain & (x == 0.0);
                b->spec[j] = lanes ? v : zero ? 0.0 : b->spec[j];
                /* With no specular product the term is 0 whatever the
                 * power: no byte to settle. */
                b->pow_now[j] = lanes & !fl->spec_zero;
                b->approx[j] |= b->pow_now[j];
                b->need_pow[j] = need & !lanes & !zero;
                any_exact |= b->need_pow[j];
            }
            for (int j = 0; any_exact && j < nb; j++)
                if (b->need_pow[j])
                    b->spec[j] = pow(b->x[j], sh);
        }
        for (int j = 0; j < FAST_BATCH; j++) {
            double n[3] = {b->n[0][j], b->n[1][j], b->n[2][j]};
            double diff = pos0(dot3(n, fl->l)), spec = b->spec[j];
            for (int k = 0; k < 3; k++)
                b->c[k][j] +=
                    fl->att * (fl->amb[k] + diff * fl->ld[k] * f->md[k] + spec * fl->ls[k] * f->ms[k]);
        }
        if (!f->may_approx)
            continue;
        /* The slack: the terms' magnitudes (diff and spec are not
         * negative) for the rounding, and for an approximated power its
         * relative bound and the 2^-1022 it may have rounded to 0,
         * through att ls ms.  A loop of its own, diff computed again: in
         * the loop above, behind the frame's test, it made the rows 25%
         * slower (one thread, 1280x960, timed in turns). */
        for (int j = 0; j < FAST_BATCH; j++) {
            double n[3] = {b->n[0][j], b->n[1][j], b->n[2][j]};
            const double diff = pos0(dot3(n, fl->l)), spec = b->spec[j];
            const double mag = fl->amb_mag + diff * fl->ldmd_mag + spec * fl->lsms_mag;
            const double moved = b->pow_now[j] ? fl->lsms_mag * (spec * FAST_POW_REL + 0x1p-1022)
                                               : 0.0;
            b->slack[j] += fl->att_abs * (mag * FAST_ROUNDING_REL + moved);
        }
    }
}

/* Lanes of the nb on the sphere that an approximated power may have
 * given another byte, and whether there is one: where some
 * channel's c 255 + 0.5, which fast_u8 truncates, lies within 255 times
 * the lane's slack of an integer, plus 1e-12 for the two roundings of
 * that product and sum (an ulp of 256 is 5.7e-14), or c or the slack is
 * not a number.  The same clamp as fast_u8; past it the byte is 0 or 255
 * either way. */
SL_SIMD_STAGE int64_t fast_batch_recheck(fast_batch *b, int nb)
{
    const double shift = 6755399441055744.0; /* 1.5 * 2^52: rounds to an integer */
    int64_t any = 0;
    for (int j = 0; j < FAST_BATCH; j++) {
        int64_t unsure = 0;
        const double room = 255.0 * b->slack[j] + 1e-12;
        for (int k = 0; k < 3; k++) {
            const double c = b->c[k][j];
            const double x = isnan(c) ? 1.0 : c < 0.0 ? 0.0 : c < 1.0 ? c : 1.0;
            const double t = x * 255.0 + 0.5;
            const double near = (t + shift) - shift;
            unsure |= (int64_t)!(fabs(t - near) > room) | (int64_t)(isnan(c) != 0);
        }
#ifdef SL_REFERENCE_RECHECK_EVERY_LANE
        /* The test build that lights every approximated lane again, so
         * the recheck's own path is held to the plain image. */
        unsure = 1;
#endif
#ifdef SL_REFERENCE_NO_RECHECK
        unsure = 0;
#endif
        b->recheck[j] = b->approx[j] & unsure & b->hit[j] & (int64_t)(j < nb);
        any |= b->recheck[j];
    }
    return any;
}

/* Columns [c0, c1) of a row black and uncovered. */
static void fast_blank(uint8_t *rgb, uint8_t *cov, int c0, int c1)
{
    if (c1 <= c0)
        return;
    memset(rgb + 3 * (size_t)c0, 0, 3 * (size_t)(c1 - c0));
    if (cov)
        memset(cov + c0, 0, (size_t)(c1 - c0));
}

/* Columns [c0, c1) of an RGBA row black, alpha 255, a word at a time
 * (byte by byte, the loop was 4% of a 1280x960 highlight reference's CPU
 * time, perf). */
static void fast_black_rgba(uint8_t *rgba, int c0, int c1)
{
    static const uint8_t black[4] = {0, 0, 0, 255};
    uint32_t word;
    memcpy(&word, black, sizeof word);
    for (int c = c0; c < c1; c++)
        memcpy(rgba + 4 * (size_t)c, &word, sizeof word);
}

/* n pixels of RGB as RGBA with alpha 255 (rgba NULL: none wanted), in
 * the rows' threads: on the main thread after them this copy was 5% of a
 * 1280x960 reference frame's CPU time (perf). */
static inline void fast_rgba(const uint8_t *rgb, uint8_t *rgba, int n)
{
    for (int j = 0; rgba && j < n; j++) {
        rgba[4 * j] = rgb[3 * j];
        rgba[4 * j + 1] = rgb[3 * j + 1];
        rgba[4 * j + 2] = rgb[3 * j + 2];
        rgba[4 * j + 3] = 255;
    }
}

/* Row row's pixel-centre y on the near plane: the spans found first and
 * the rows computed after must be of the same y, bit for bit. */
static inline double fast_row_y(const fast_frame *f, int row)
{
    return f->o[3] - (row + 0.5) * (f->o[3] - f->o[2]) / f->h;
}

static SL_SIMD_CLONES void fast_rows(void *ctx, int row0, int row1)
{
    const fast_frame *f = ctx;
    fast_batch b;
    for (int row = row0; row < row1; row++) {
        const double y = fast_row_y(f, row);
        int out_row = f->bottom_up ? f->h - 1 - row : row;
        uint8_t *pix = f->rgb + 3 * (size_t)out_row * (size_t)f->w;
        uint8_t *cov = f->cov ? f->cov + (size_t)out_row * (size_t)f->w : NULL;
        uint8_t *rgba = f->rgba ? f->rgba + 4 * (size_t)out_row * (size_t)f->w : NULL;
        const int c0 = f->spans[2 * row], c1 = f->spans[2 * row + 1];
        /* Every byte of the row is written, so buffers of an earlier frame
         * serve as they are: black and uncovered outside the span.  The
         * RGBA copy is drawn only inside the coverage's rectangle, which
         * the spans' holds: outside that, its row stays as it was (the
         * blank across whole rows was 5% of a 1280x960 frame, perf). */
        fast_blank(pix, cov, 0, c0);
        fast_blank(pix, cov, c1, f->w);
        if (rgba && row >= f->rows[0] && row < f->rows[1]) {
            fast_black_rgba(rgba, f->cols[0], c0 < f->cols[1] ? c0 : f->cols[1]);
            fast_black_rgba(rgba, c1 > f->cols[0] ? c1 : f->cols[0], f->cols[1]);
        }
        for (int col0 = c0; col0 < c1; col0 += FAST_BATCH) {
            int nb = c1 - col0 < FAST_BATCH ? c1 - col0 : FAST_BATCH;
            fast_batch_geometry(f, &b, col0, y);
            if (f->lighting && f->vector_lights) {
                fast_batch_directional(f, &b, nb);
                for (int j = 0; j < FAST_BATCH; j++)
                    for (int k = 0; k < 3; k++)
                        b.bytes[k][j] = fast_u8(b.c[k][j]);
                /* The lanes an approximated power leaves unsure, lit
                 * again with pow: their n is the flipped one, so as a
                 * front face. */
                const bool recheck = f->may_approx && fast_batch_recheck(&b, nb);
                for (int j = 0; recheck && j < nb; j++)
                    if (b.recheck[j]) {
                        /* Vector lights: fast_color reads no eye point. */
                        static const double p[3] = {0.0, 0.0, 0.0};
                        const double n[3] = {b.n[0][j], b.n[1][j], b.n[2][j]};
                        uint8_t px[3];
                        fast_color(f, p, n, false, px);
                        for (int k = 0; k < 3; k++)
                            b.bytes[k][j] = px[k];
                    }
            }
            if (f->lighting && f->vector_lights) {
                /* Every lane of the span with no branch, so as SIMD: a
                 * pixel off the disc is written black, as the row is
                 * outside its span, and no other row writes it. */
                uint8_t *px = pix + 3 * (size_t)col0;
                for (int j = 0; j < nb; j++) {
                    const int64_t on = b.hit[j];
                    for (int k = 0; k < 3; k++)
                        px[3 * j + k] = (uint8_t)(on ? b.bytes[k][j] : 0);
                }
                for (int j = 0; cov && j < nb; j++)
                    cov[col0 + j] = (uint8_t)(b.hit[j] != 0);
                fast_rgba(px, rgba ? rgba + 4 * (size_t)col0 : NULL, nb);
                continue;
            }
            for (int j = 0; j < nb; j++) {
                uint8_t *px = pix + 3 * (size_t)(col0 + j);
                if (cov)
                    cov[col0 + j] = (uint8_t)(b.hit[j] != 0);
                if (!b.hit[j]) {
                    memset(px, 0, 3);
                    continue;
                }
                if (!f->lighting) {
                    memcpy(px, f->unlit, 3);
                } else if (f->vector_lights) {
                    for (int k = 0; k < 3; k++)
                        px[k] = (uint8_t)b.bytes[k][j];
                } else {
                    const double p[3] = {b.p[0][j], b.p[1][j], b.p[2][j]},
                                 n[3] = {b.n[0][j], b.n[1][j], b.n[2][j]};
                    fast_color(f, p, n, b.back[j], px);
                }
            }
            fast_rgba(pix + 3 * (size_t)col0, rgba ? rgba + 4 * (size_t)col0 : NULL, nb);
        }
    }
}

/* The plain image (the one material of two sides, which the fast form
 * does not hold) into b, rows flipped for bottom_up. */
static bool plain_into(const sl_scene *s, const sl_camera *cam, double rot_x, double rot_y, int w,
                       int h, bool bottom_up, const sl_reference_bufs *b, char *err,
                       size_t errlen)
{
    sl_image img = {0};
    uint8_t *cov = malloc((size_t)w * (size_t)h);
    if (!cov) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return false;
    }
    if (!sl_reference_image_plain(s, cam, rot_x, rot_y, w, h, &img, cov, err, errlen)) {
        free(cov);
        return false;
    }
    for (int r = 0; r < h; r++) {
        const size_t from = (size_t)(bottom_up ? h - 1 - r : r) * (size_t)w;
        const size_t to = (size_t)r * (size_t)w;
        memcpy(b->rgb + 3 * to, img.pixels + 3 * from, 3 * (size_t)w);
        if (b->cov)
            memcpy(b->cov + to, cov + from, (size_t)w);
        fast_rgba(img.pixels + 3 * from, b->rgba ? b->rgba + 4 * to : NULL, w);
    }
    sl_image_free(&img);
    free(cov);
    return true;
}

bool sl_reference_image_rows(const sl_scene *s, const sl_camera *cam, double rot_x, double rot_y,
                             int w, int h, sl_row_pool *pool, bool bottom_up, sl_image *out,
                             uint8_t *coverage, char *err, size_t errlen)
{
    memset(out, 0, sizeof *out);
    if (s->object != SL_OBJECT_SPHERE) {
        snprintf(err, errlen, "scene '%s' shows no sphere: the reference needs the sphere",
                 s->name);
        return false;
    }
    if (!sl_image_alloc(out, w, h, err, errlen))
        return false;
    const sl_reference_bufs b = {out->pixels, coverage, NULL};
    if (!sl_reference_image_into(s, cam, rot_x, rot_y, w, h, pool, bottom_up, &b, err, errlen)) {
        sl_image_free(out);
        return false;
    }
    return true;
}

bool sl_reference_image_into(const sl_scene *s, const sl_camera *cam, double rot_x, double rot_y,
                             int w, int h, sl_row_pool *pool, bool bottom_up,
                             const sl_reference_bufs *bufs, char *err, size_t errlen)
{
    if (!sl_image_size_ok(w, h, err, errlen))
        return false;
    if (s->object != SL_OBJECT_SPHERE) {
        snprintf(err, errlen, "scene '%s' shows no sphere: the reference needs the sphere",
                 s->name);
        return false;
    }
    /* The fast form holds one material: a back of its own, lit two-sided,
     * takes the plain image (rows flipped for bottom_up). */
    if (s->back_own && s->two_side && s->lighting)
        return plain_into(s, cam, rot_x, rot_y, w, h, bottom_up, bufs, err, errlen);
    fast_frame *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        return false;
    }
    double det;
    sl_reference_modelview_camera(cam, rot_x, rot_y, s->scale, f->m);
    if (!inverse3(f->m, f->inv, &det)) {
        snprintf(err, errlen, "scale %g,%g,%g is singular: expected no zero component",
                 (double)s->scale[0], (double)s->scale[1], (double)s->scale[2]);
        free(f);
        return false;
    }
    /* Past the last column, FAST_BATCH more for the last batch's lanes. */
    double *xs = malloc(((size_t)w + FAST_BATCH) * sizeof *xs);
    if (!xs) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        free(f);
        return false;
    }
    f->s = s;
    f->w = w;
    f->h = h;
    f->bottom_up = bottom_up;
    f->rgb = bufs->rgb;
    f->cov = bufs->cov;
    f->rgba = bufs->rgba;
    sl_camera_projection(cam, w, h, f->o);
    f->persp = cam->projection == SL_PROJ_PERSPECTIVE;
    const double t[3] = {f->m[12], f->m[13], f->m[14]};
    for (int k = 0; k < 3; k++) {
        f->dir[k] = -f->inv[6 + k];
        f->o0[k] = -(f->inv[k] * t[0] + f->inv[3 + k] * t[1] + f->inv[6 + k] * t[2]);
    }
    f->mirrored = det < 0.0;
    for (int col = 0; col < w + FAST_BATCH; col++)
        xs[col] = f->o[0] + (col + 0.5) * (f->o[1] - f->o[0]) / w;
    f->xs = xs;
    f->rescale = s->normalize == SL_NORMALIZE_RESCALE;
    if (f->rescale) {
        double f2 = f->inv[2] * f->inv[2] + f->inv[5] * f->inv[5] + f->inv[8] * f->inv[8];
        /* f2 = 0 leaves the normal as it is: a factor of 1. */
        f->rescale_f = f2 > 0.0 ? 1.0 / sqrt(f2) : 1.0;
    }
    sl_scene es;
    sl_reference_eye_scene(s, cam, rot_x, rot_y, &es);
    f->lighting = es.lighting;
    f->two_side = es.two_side;
    f->local_viewer = es.local_viewer;
    for (int k = 0; k < 3; k++)
        f->unlit[k] = fast_u8(es.color[k]);
    mat_d mat;
    material_of(&es, false, &mat);
    for (int k = 0; k < 3; k++) {
        f->base[k] = mat.emission[k] + es.model_ambient[k] * mat.ambient[k];
        f->md[k] = mat.diffuse[k];
        f->ms[k] = mat.specular[k];
    }
    f->shin_zero = mat.shininess == 0.0;
    f->shin = fmin(mat.shininess, 128.0);
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        if (es.lights[i].enabled)
            fast_light_init(f, &es.lights[i], &mat, &f->lights[f->n_lights++]);
    f->vector_lights = !f->local_viewer;
    for (int i = 0; i < f->n_lights; i++)
        f->vector_lights = f->vector_lights && !f->lights[i].positional;
    f->may_approx = false;
    for (int i = 0; i < f->n_lights; i++)
        f->may_approx = f->may_approx || !f->lights[i].spec_zero;
    f->may_approx = f->may_approx && f->lighting && f->vector_lights && !f->shin_zero &&
                    f->shin != 1.0 && f->shin > 0.0;
    /* The spans first, on this thread (a quadratic and a few rays a row),
     * for the rectangle they reach. */
    int *spans = malloc(2 * (size_t)h * sizeof *spans);
    if (!spans) {
        snprintf(err, errlen, "out of memory for a %dx%d reference", w, h);
        free(xs);
        free(f);
        return false;
    }
    f->cols[0] = w;
    f->cols[1] = 0;
    f->rows[0] = h;
    f->rows[1] = 0;
    for (int row = 0; row < h; row++) {
        const double y = fast_row_y(f, row);
        int *c = spans + 2 * (size_t)row;
        fast_span(f, y, &c[0], &c[1]);
        if (c[1] > c[0]) {
            f->cols[0] = c[0] < f->cols[0] ? c[0] : f->cols[0];
            f->cols[1] = c[1] > f->cols[1] ? c[1] : f->cols[1];
            f->rows[0] = row < f->rows[0] ? row : f->rows[0];
            f->rows[1] = row + 1;
        }
    }
    f->spans = spans;
    sl_row_pool_run(pool, h, fast_rows, f);
    free(spans);
    free(xs);
    free(f);
    return true;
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
    return sl_reference_image_rows(s, cam, rot_x, rot_y, w, h, NULL, false, out, coverage, err,
                                   errlen);
}

/* --- the image, plain ---------------------------------------------------
 * Every pixel on its own through sl_reference_vertex_color: the
 * definition the fast image above is held to, byte for byte. */
bool sl_reference_image_plain(const sl_scene *s, const sl_camera *cam, double rot_x, double rot_y,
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
            if (disc > 0.0)
                hit = sphere_hit(s, org, d, qa, qb, sqrt(disc), u, &inside);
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
