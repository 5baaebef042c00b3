/* scene.c - GL's defaults, the presets and validation (see scene.h). */
#include "core/scene/scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/math/parse.h"

static void set4(float *d, float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
}

const char *sl_light_kind(const sl_light *l)
{
    if (l->position[3] == 0.0f)
        return "directional";
    return l->spot_cutoff == 180.0f ? "point" : "spot";
}

bool sl_light_is_black(const sl_light *l)
{
    for (int k = 0; k < 3; k++)
        if (l->ambient[k] != 0.0f || l->diffuse[k] != 0.0f || l->specular[k] != 0.0f)
            return false;
    return true;
}

void sl_light_gl_defaults(sl_light *l, int index)
{
    memset(l, 0, sizeof *l);
    set4(l->ambient, 0, 0, 0, 1);
    if (index == 0) {
        set4(l->diffuse, 1, 1, 1, 1);
        set4(l->specular, 1, 1, 1, 1);
    } else {
        set4(l->diffuse, 0, 0, 0, 1);
        set4(l->specular, 0, 0, 0, 1);
    }
    set4(l->position, 0, 0, 1, 0);
    l->spot_direction[2] = -1.0f;
    l->spot_cutoff = 180.0f;
    l->spot_exponent = 0.0f;
    l->attenuation[0] = 1.0f;
}

void sl_scene_gl_defaults(sl_scene *s)
{
    memset(s, 0, sizeof *s);
    snprintf(s->name, sizeof s->name, "%s", "default");
    s->lighting = true;
    set4(s->model_ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(s->color, 1, 1, 1, 1);
    set4(s->material.ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(s->material.diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    set4(s->material.specular, 0, 0, 0, 1);
    set4(s->material.emission, 0, 0, 0, 1);
    s->back = s->material;
    for (int i = 0; i < SL_MAX_LIGHTS; i++)
        sl_light_gl_defaults(&s->lights[i], i);
    s->object = SL_OBJECT_SPHERE;
    s->scale[0] = s->scale[1] = s->scale[2] = 1.0f;
}

/* Slides 66-67: one white light from the viewer (position left at GL's
 * default), no specular, a warm diffuse material. */
static void preset_lecture(sl_scene *s)
{
    sl_light *l = &s->lights[0];
    l->enabled = true;
    set4(l->ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(l->diffuse, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->specular, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s->material.specular, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(s->material.diffuse, 0.8f, 0.6f, 0.4f, 1.0f);
    set4(s->material.ambient, 0.8f, 0.6f, 0.4f, 1.0f);
    s->material.shininess = 20.0f;
}

/* Slide 4's light (white, specular on) with slide 5's material.  Slide 5
 * sets GL_AMBIENT twice (the second call meant GL_DIFFUSE, as slide 26
 * writes it); here ambient and diffuse are both (0.1,0.5,0.8).  Slide 4
 * puts the light at (-1,1,-1,0), behind the sphere, where the viewer sees
 * only a rim; this preset keeps the slide's values, "highlight" below
 * brings the light to the front. */
static void preset_slides_4_5(sl_scene *s, float z)
{
    sl_light *l = &s->lights[0];
    l->enabled = true;
    set4(l->ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(l->diffuse, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->specular, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->position, -1.0f, 1.0f, z, 0.0f);
    set4(s->material.ambient, 0.1f, 0.5f, 0.8f, 1.0f);
    set4(s->material.diffuse, 0.1f, 0.5f, 0.8f, 1.0f);
    set4(s->material.specular, 1.0f, 1.0f, 1.0f, 1.0f);
    s->material.shininess = 5.0f;
}

static void preset_slide4(sl_scene *s) { preset_slides_4_5(s, -1.0f); }

/* The same light moved in front (z = +1) with a tighter highlight
 * (shininess 40): the case where Gouraud visibly loses the highlight
 * between vertices. */
static void preset_highlight(sl_scene *s)
{
    preset_slides_4_5(s, 1.0f);
    s->material.shininess = 40.0f;
}

/* ---- one preset per light type (slides 3-24), with the lecture's values ---- */

/* Slides 22 and 26: the white light of slide 22 with the blue material of
 * slide 26 (shininess 5).  Slide 22 puts the light at (-1,1,-1), behind
 * the sphere; the light-type presets bring it in front (z = +1), where the
 * difference between the types shows. */
static void light_slide22(sl_scene *s, float w)
{
    preset_slides_4_5(s, 1.0f);
    s->lights[0].position[3] = w;
}

/* Slide 20: global ambient only; every light off.  What is left is
 * model_ambient * material ambient, the same on every pixel. */
static void preset_ambient(sl_scene *s)
{
    preset_lecture(s);
    s->lights[0].enabled = false;
    set4(s->model_ambient, 0.5f, 0.5f, 0.5f, 1.0f);
}

/* Slide 23, distant source: w = 0, the light's direction. */
static void preset_directional(sl_scene *s) { light_slide22(s, 0.0f); }

/* Slide 23, point source: the same numbers with w = 1, a point
 * sqrt(3) from the centre: the lit cap is smaller, the highlight moves. */
static void preset_point(sl_scene *s) { light_slide22(s, 1.0f); }

/* Slides 8-9: the point source dimmed by 1/(a + b q + c q^2) with
 * (a,b,c) = (1, 0.5, 0.25): 0.67 at the nearest point (q = 0.73), 0.33
 * at q = 2 on the rim. */
static void preset_attenuation(sl_scene *s)
{
    preset_point(s);
    s->lights[0].attenuation[0] = 1.0f;
    s->lights[0].attenuation[1] = 0.5f;
    s->lights[0].attenuation[2] = 0.25f;
}

/* Slide 24's cutoff 45 and exponent 2, from a point at (1.5,1.5,2)
 * (2.92 from the centre, so the sphere spans 20 degrees about the axis)
 * aimed at the centre: the whole sphere inside the cone. */
static void spot_at(sl_scene *s, float cutoff, float dx, float dy, float dz)
{
    preset_slides_4_5(s, 1.0f);
    sl_light *l = &s->lights[0];
    set4(l->position, 1.5f, 1.5f, 2.0f, 1.0f);
    l->spot_direction[0] = dx;
    l->spot_direction[1] = dy;
    l->spot_direction[2] = dz;
    l->spot_cutoff = cutoff;
    l->spot_exponent = 2.0f;
}

static void preset_spot(sl_scene *s) { spot_at(s, 45.0f, -1.5f, -1.5f, -2.0f); }

/* Cutoff 12 on the same axis: the cone's edge crosses the sphere, a lit
 * disc with a hard rim (GL has no penumbra). */
static void preset_spot_edge(sl_scene *s) { spot_at(s, 12.0f, -1.5f, -1.5f, -2.0f); }

/* Cutoff 12 pointing straight down -z: the sphere's centre is 46.7
 * degrees off the axis and its edge at least 26.7, all outside the cone:
 * the light adds nothing, not even its ambient. */
static void preset_spot_outside(sl_scene *s) { spot_at(s, 12.0f, 0.0f, 0.0f, -1.0f); }

/* Slide 24 exactly: the spot at slide 23's point (-1,1,-1,1) aimed along
 * (-1,-1,0).  The centre is 90 degrees off that axis, so the whole sphere
 * is outside the 45-degree cone: only the global ambient is left. */
static void preset_slide24(sl_scene *s)
{
    preset_slides_4_5(s, -1.0f);
    sl_light *l = &s->lights[0];
    l->position[3] = 1.0f;
    l->spot_direction[0] = -1.0f;
    l->spot_direction[1] = -1.0f;
    l->spot_direction[2] = 0.0f;
    l->spot_cutoff = 45.0f;
    l->spot_exponent = 2.0f;
}

/* Slide 17: two lights at once.  Light 0 is slide 22's white light in
 * front; light 1 a reddish point source low on the right, with its own
 * highlight.  The material is GL's default with a white specular. */
static void preset_two_lights(sl_scene *s)
{
    preset_directional(s);
    set4(s->material.ambient, 0.2f, 0.2f, 0.2f, 1.0f);
    set4(s->material.diffuse, 0.8f, 0.8f, 0.8f, 1.0f);
    set4(s->material.specular, 1.0f, 1.0f, 1.0f, 1.0f);
    s->material.shininess = 30.0f;
    sl_light *l = &s->lights[1];
    l->enabled = true;
    set4(l->ambient, 0.0f, 0.0f, 0.0f, 1.0f);
    set4(l->diffuse, 1.0f, 0.3f, 0.2f, 1.0f);
    set4(l->specular, 1.0f, 1.0f, 1.0f, 1.0f);
    set4(l->position, 1.5f, -1.0f, 1.5f, 1.0f);
}

/* Slide 28: glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE) and
 * glColor3f(0, 0, 0.8): the diffuse colour comes from glColor, the rest
 * of the lecture material stays. */
static void preset_color_material(sl_scene *s)
{
    preset_lecture(s);
    s->color_material = SL_CM_DIFFUSE;
    set4(s->color, 0.0f, 0.0f, 0.8f, 1.0f);
}

/* Slides 33-38: the colour-cycled triangle fan, lighting off.  GL_FLAT or
 * GL_SMOOTH comes from the mode, as for the sphere (flat is GL_FLAT). */
static void preset_fan(sl_scene *s)
{
    s->lighting = false;
    s->object = SL_OBJECT_FAN;
}

/* The fan with slide 32's glShadeModel(GL_FLAT) or slide 36's GL_SMOOTH
 * fixed, whatever the mode. */
static void preset_fan_flat(sl_scene *s)
{
    preset_fan(s);
    s->shade = SL_SHADE_FLAT;
}

static void preset_fan_smooth(sl_scene *s)
{
    preset_fan(s);
    s->shade = SL_SHADE_SMOOTH;
}

/* Slide 59: sphere normals at the vertices but GL_FLAT: each triangle
 * takes the colour lit with its last vertex's normal. */
static void preset_sphere_normals_flat(sl_scene *s)
{
    preset_lecture(s);
    s->shade = SL_SHADE_FLAT;
}

/* Slides 43-45: the model scaled by glScalef, its normals left as they
 * are, renormalized, or rescaled.  Uniform 0.5 makes every normal 2 long
 * (the inverse transpose scales by 1/0.5); (1, 0.5, 1) bends them too. */
static void norm_case(sl_scene *s, bool uniform, sl_normalize_mode mode)
{
    preset_directional(s);
    s->scale[0] = uniform ? 0.5f : 1.0f;
    s->scale[1] = 0.5f;
    s->scale[2] = uniform ? 0.5f : 1.0f;
    s->normalize = mode;
}

static void preset_norm_u_off(sl_scene *s) { norm_case(s, true, SL_NORMALIZE_OFF); }
static void preset_norm_u_rescale(sl_scene *s) { norm_case(s, true, SL_NORMALIZE_RESCALE); }
static void preset_norm_u_normalize(sl_scene *s) { norm_case(s, true, SL_NORMALIZE_ON); }
static void preset_norm_n_off(sl_scene *s) { norm_case(s, false, SL_NORMALIZE_OFF); }
static void preset_norm_n_rescale(sl_scene *s) { norm_case(s, false, SL_NORMALIZE_RESCALE); }
static void preset_norm_n_normalize(sl_scene *s) { norm_case(s, false, SL_NORMALIZE_ON); }

typedef struct preset {
    const char *name;
    const char *summary;
    void (*build)(sl_scene *);
} preset;

static const preset presets[] = {
    {"lecture", "slides 66-67: white light from the viewer, diffuse (0.8,0.6,0.4)", preset_lecture},
    {"slide4", "slides 4-5 exactly: light at (-1,1,-1,0) behind the sphere, specular, shininess 5", preset_slide4},
    {"highlight", "slides 4-5's light moved in front (-1,1,1,0), shininess 40: Gouraud's weakness", preset_highlight},
    {"ambient", "slide 20: global ambient 0.5 only, every light off", preset_ambient},
    {"directional", "slides 22-23: distant light (-1,1,1,0), slide 26's material", preset_directional},
    {"point", "slide 23: point light at (-1,1,1,1), slide 26's material", preset_point},
    {"attenuation", "slides 8-9: the point light with attenuation 1 0.5 0.25", preset_attenuation},
    {"spot", "slide 24: cutoff 45, exponent 2, aimed at the sphere (inside the cone)", preset_spot},
    {"spot-edge", "spotlight with cutoff 12: the cone's edge crosses the sphere", preset_spot_edge},
    {"spot-outside", "spotlight with cutoff 12 aimed past the sphere: outside the cone", preset_spot_outside},
    {"slide24", "slide 24 exactly: spot at (-1,1,-1,1) along (-1,-1,0), the sphere outside", preset_slide24},
    {"two-lights", "slide 17: a white distant light and a red point light", preset_two_lights},
    {"color-material", "slide 28: GL_COLOR_MATERIAL on GL_DIFFUSE, glColor3f(0,0,0.8)", preset_color_material},
    {"fan", "slides 33-38: the colour-cycled triangle fan, lighting off (mode flat or smooth)", preset_fan},
    {"fan-flat", "slides 32-34: the fan with GL_FLAT in every mode: each triangle its last vertex's colour", preset_fan_flat},
    {"fan-smooth", "slides 36-38: the fan with GL_SMOOTH in every mode: the colours blend", preset_fan_smooth},
    {"sphere-normals-flat", "slide 59: sphere normals under GL_FLAT (use --mode interpolate or subdivide)", preset_sphere_normals_flat},
    {"norm-uniform-off", "slides 43-45: glScalef(0.5,0.5,0.5), normals not renormalized (wrong)", preset_norm_u_off},
    {"norm-uniform-rescale", "slides 43-45: glScalef(0.5,0.5,0.5) with GL_RESCALE_NORMAL (right)", preset_norm_u_rescale},
    {"norm-uniform-normalize", "slides 43-45: glScalef(0.5,0.5,0.5) with GL_NORMALIZE (right)", preset_norm_u_normalize},
    {"norm-nonuniform-off", "slides 43-45: glScalef(1,0.5,1), normals not renormalized (wrong)", preset_norm_n_off},
    {"norm-nonuniform-rescale", "slides 43-45: glScalef(1,0.5,1) with GL_RESCALE_NORMAL (still wrong)", preset_norm_n_rescale},
    {"norm-nonuniform-normalize", "slides 43-45: glScalef(1,0.5,1) with GL_NORMALIZE (right)", preset_norm_n_normalize},
};
#define PRESET_COUNT ((int)(sizeof presets / sizeof presets[0]))

int sl_scene_preset_count(void) { return PRESET_COUNT; }

const char *sl_scene_preset_name(int i)
{
    return i >= 0 && i < PRESET_COUNT ? presets[i].name : NULL;
}

const char *sl_scene_preset_summary(int i)
{
    return i >= 0 && i < PRESET_COUNT ? presets[i].summary : NULL;
}

static const char *preset_name(int i)
{
    return presets[i].name;
}

const char *sl_scene_preset_list(char *buf, size_t size)
{
    return sl_list_names(buf, size, PRESET_COUNT, preset_name);
}

bool sl_scene_preset(const char *name, sl_scene *out)
{
    for (int i = 0; i < PRESET_COUNT; i++) {
        if (strcmp(name, presets[i].name) == 0) {
            sl_scene_gl_defaults(out);
            presets[i].build(out);
            snprintf(out->name, sizeof out->name, "%s", presets[i].name);
            return true;
        }
    }
    return false;
}

static bool finite_n(const float *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return false;
    return true;
}

#define CHECK(cond, ...)                                \
    do {                                                \
        if (!(cond)) {                                  \
            if (err && errlen)                          \
                snprintf(err, errlen, __VA_ARGS__);     \
            return false;                               \
        }                                               \
    } while (0)

bool sl_scene_validate(const sl_scene *s, char *err, size_t errlen)
{
    const sl_material *m = &s->material;
    CHECK(finite_n(s->model_ambient, 4), "model ambient is not finite: expected 4 finite numbers");
    CHECK(finite_n(s->color, 4), "color is not finite: expected 4 finite numbers");
    CHECK(finite_n(m->ambient, 4) && finite_n(m->diffuse, 4) && finite_n(m->specular, 4) &&
              finite_n(m->emission, 4),
          "material colour is not finite: expected finite numbers");
    CHECK(isfinite(m->shininess) && m->shininess >= 0.0f && m->shininess <= 128.0f,
          "material shininess %g is out of range: expected 0 to 128", (double)m->shininess);
    const sl_material *bk = &s->back;
    CHECK(!s->back_own || (finite_n(bk->ambient, 4) && finite_n(bk->diffuse, 4) &&
                           finite_n(bk->specular, 4) && finite_n(bk->emission, 4)),
          "back material colour is not finite: expected finite numbers");
    CHECK(!s->back_own ||
              (isfinite(bk->shininess) && bk->shininess >= 0.0f && bk->shininess <= 128.0f),
          "back material shininess %g is out of range: expected 0 to 128", (double)bk->shininess);
    CHECK(finite_n(s->scale, 3), "scale is not finite: expected 3 finite numbers");
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (!l->enabled)
            continue;
        CHECK(finite_n(l->ambient, 4) && finite_n(l->diffuse, 4) && finite_n(l->specular, 4),
              "light%d colour is not finite: expected finite numbers", i);
        CHECK(finite_n(l->position, 4), "light%d position is not finite: expected 4 finite numbers", i);
        CHECK(finite_n(l->spot_direction, 3),
              "light%d spot_direction is not finite: expected 3 finite numbers", i);
        CHECK(isfinite(l->spot_cutoff) &&
                  ((l->spot_cutoff >= 0.0f && l->spot_cutoff <= 90.0f) || l->spot_cutoff == 180.0f),
              "light%d spot_cutoff %g is out of range: expected 0 to 90, or 180", i,
              (double)l->spot_cutoff);
        CHECK(isfinite(l->spot_exponent) && l->spot_exponent >= 0.0f && l->spot_exponent <= 128.0f,
              "light%d spot_exponent %g is out of range: expected 0 to 128", i,
              (double)l->spot_exponent);
        if (l->spot_cutoff != 180.0f)
            CHECK(l->spot_direction[0] != 0.0f || l->spot_direction[1] != 0.0f ||
                      l->spot_direction[2] != 0.0f,
                  "light%d spot_direction is zero: expected a direction for a spotlight", i);
        for (int k = 0; k < 3; k++)
            CHECK(isfinite(l->attenuation[k]) && l->attenuation[k] >= 0.0f,
                  "light%d attenuation factor %d is %g: expected a number >= 0", i, k,
                  (double)l->attenuation[k]);
        CHECK(l->attenuation[0] > 0.0f || l->attenuation[1] > 0.0f || l->attenuation[2] > 0.0f,
              "light%d attenuation is 0 0 0: expected at least one factor > 0 (1/0 is infinite)", i);
    }
    return true;
}

