/* scene.c - GL's defaults, the presets and validation (see scene.h). */
#include "shading/scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void set4(float *d, float a, float b, float c, float e)
{
    d[0] = a;
    d[1] = b;
    d[2] = c;
    d[3] = e;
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

typedef struct preset {
    const char *name;
    const char *summary;
    void (*build)(sl_scene *);
} preset;

static const preset presets[] = {
    {"lecture", "slides 66-67: white light from the viewer, diffuse (0.8,0.6,0.4)", preset_lecture},
    {"slide4", "slides 4-5 exactly: light at (-1,1,-1,0) behind the sphere, specular, shininess 5", preset_slide4},
    {"highlight", "slides 4-5's light moved in front (-1,1,1,0), shininess 40: Gouraud's weakness", preset_highlight},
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

const char *sl_scene_preset_list(char *buf, size_t size)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int i = 0; i < PRESET_COUNT && n < size; i++)
        n += (size_t)snprintf(buf + n, size - n, "%s%s", i ? ", " : "", presets[i].name);
    return buf;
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

bool sl_scene_resolve(const char *name_or_path, sl_scene *out, char *err, size_t errlen)
{
    if (sl_scene_preset(name_or_path, out))
        return true;
    char names[256];
    if (err && errlen)
        snprintf(err, errlen, "unknown scene '%.60s': expected a scene file or one of %s",
                 name_or_path, sl_scene_preset_list(names, sizeof names));
    return false;
}
