/* lab_lights.c - the light and material keys (see lab_lights.h).
 *
 * Pure state changes like the rest of the key handler; each key keeps
 * every value inside what GL accepts (colours in [0,1] by habit,
 * shininess in [0,128], positions finite and a direction never zero), so
 * no key sequence can reach a state sl_scene_validate refuses. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/lab/keys/lab_lights.h"
#include "core/scene/materials.h"

/* One preset per light type, in the order of slides 3-24. */
static const struct {
    const char *preset;
    const char *message;
} light_setups[] = {
    {"lecture", "light: the lecture's, from the viewer (slides 66-67)"},
    {"ambient", "light: global ambient only (slide 20)"},
    {"directional", "light: directional, w = 0 (slides 22-23)"},
    {"point", "light: point, w = 1 (slide 23)"},
    {"attenuation", "light: point with attenuation 1 0.5 0.25 (slides 8-9)"},
    {"spot", "light: spotlight, cutoff 45, exponent 2 (slide 24)"},
    {"spot-edge", "light: spotlight, cutoff 12: the cone's edge"},
    {"spot-outside", "light: spotlight aimed past the sphere"},
    {"two-lights", "light: two lights at once (slide 17)"},
};
#define LIGHT_SETUPS ((int)(sizeof light_setups / sizeof light_setups[0]))

/* Slides 43-45: no scaling, then a uniform and a non-uniform glScalef,
 * each with normals left alone, GL_RESCALE_NORMAL and GL_NORMALIZE. */
static const struct {
    float scale[3];
    sl_normalize_mode mode;
    const char *message;
} norm_cases[] = {
    {{1.0f, 1.0f, 1.0f}, SL_NORMALIZE_OFF, "normals: no scaling"},
    {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_OFF, "glScalef(0.5,0.5,0.5), normals as they are: wrong"},
    {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_RESCALE, "glScalef(0.5,0.5,0.5) + GL_RESCALE_NORMAL: right"},
    {{0.5f, 0.5f, 0.5f}, SL_NORMALIZE_ON, "glScalef(0.5,0.5,0.5) + GL_NORMALIZE: right"},
    {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_OFF, "glScalef(1,0.5,1), normals as they are: wrong"},
    {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_RESCALE, "glScalef(1,0.5,1) + GL_RESCALE_NORMAL: still wrong"},
    {{1.0f, 0.5f, 1.0f}, SL_NORMALIZE_ON, "glScalef(1,0.5,1) + GL_NORMALIZE: right"},
};
#define NORM_CASES ((int)(sizeof norm_cases / sizeof norm_cases[0]))

static float clampf(float v, float lo, float hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Adds step to the RGB of a colour, each channel kept in [0,1] and on a
 * multiple of the step: float sums drift (ten steps of 0.05 from 0 made
 * 0.50000006, which the GL-call panel then printed), rounding in double
 * to the nearest multiple keeps the value the panel shows. */
/* One step of an intensity within the lab's 0 to 1; whether it moved. */
static bool nudge(float *rgba, float step)
{
    double q = fabs((double)step);
    bool moved = false;
    for (int i = 0; i < 3; i++) {
        double v = round(((double)rgba[i] + (double)step) / q) * q;
        float was = rgba[i];
        rgba[i] = clampf((float)v, 0.0f, 1.0f);
        moved = moved || rgba[i] != was;
    }
    return moved;
}

/* What an intensity key did, in lab->said: the term's new value, or that
 * it is at the end of the lab's range (every key does something visible
 * or says why not), then any note on what hides it. */
static const char *said_intensity(sl_lab *lab, const char *term, const float *rgba, bool moved,
                                  bool up, const char *note)
{
    char value[64];
    if (rgba[0] == rgba[1] && rgba[1] == rgba[2])
        snprintf(value, sizeof value, "%.2g", (double)rgba[0]);
    else
        snprintf(value, sizeof value, "(%.2g, %.2g, %.2g)", (double)rgba[0], (double)rgba[1],
                 (double)rgba[2]);
    int n = moved ? snprintf(lab->said, sizeof lab->said, "%s %s", term, value)
                  : snprintf(lab->said, sizeof lab->said,
                             "%s is %s, the end of the lab's range 0 to 1 (GL takes any value)",
                             term, up ? "at 1" : "at 0");
    if (note && n > 0 && (size_t)n < sizeof lab->said)
        snprintf(lab->said + n, sizeof lab->said - (size_t)n, "; %s", note);
    return lab->said;
}

/* The next entry of a cycle; from "none yet" (-1) the entry after the one
 * the scene already shows (`at`, or -1 when it shows none), so the first
 * press always changes the picture. */
static int cycle(int i, int at, int count, int dir)
{
    if (i < 0 && at < 0)
        return dir > 0 ? 0 : count - 1;
    if (i < 0)
        i = at;
    return ((i + dir) % count + count) % count;
}

/* The light set-up whose preset the start scene is, or -1. */
static int setup_shown(const sl_lab *lab)
{
    for (int i = 0; i < LIGHT_SETUPS; i++)
        if (strcmp(light_setups[i].preset, lab->start.scene.name) == 0)
            return i;
    return -1;
}

/* The material preset equal to the scene's material, or -1. */
static int material_shown(const sl_scene *s)
{
    for (int i = 0; i < sl_material_count(); i++)
        if (memcmp(&sl_material_at(i)->material, &s->material, sizeof s->material) == 0)
            return i;
    return -1;
}

/* Why a specular key changes nothing visible: the specular term is
 * k_s L_s (n.h)^s (slide 19), zero whenever either factor is. */
static const char *specular_hidden(const sl_scene *s)
{
    const float *ks = s->material.specular, *ls = s->lights[0].specular;
    if (ks[0] == 0.0f && ks[1] == 0.0f && ks[2] == 0.0f)
        return "no highlight: the material's specular is 0 (slides 66-67); t picks a shiny one";
    if (ls[0] == 0.0f && ls[1] == 0.0f && ls[2] == 0.0f)
        return "no highlight: light 0's specular is 0; x raises it";
    return NULL;
}

bool sl_lights_have_specular(const sl_scene *s)
{
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const float *ls = s->lights[i].specular;
        if (s->lights[i].enabled && (ls[0] != 0.0f || ls[1] != 0.0f || ls[2] != 0.0f))
            return true;
    }
    return false;
}

const char *sl_no_specular(const sl_scene *s)
{
    const float *ks = s->material.specular;
    bool material = ks[0] != 0.0f || ks[1] != 0.0f || ks[2] != 0.0f;
    bool light = sl_lights_have_specular(s);
    if (!material && !light)
        return "no specular light or material (slides 66-67): x raises the light's and t picks "
               "a shiny material, or use the highlight scene";
    if (!material)
        return "the material has no specular: t picks a shiny one, or use the highlight scene";
    if (!light)
        return "no specular light: press x, or use the highlight scene";
    return NULL;
}

/* The fan (slides 33-38) is drawn with lighting off: lights and materials
 * change nothing in it, so their keys say so instead. */
static bool is_fan(const sl_lab *lab)
{
    return lab->s.scene.object == SL_OBJECT_FAN;
}
#define FAN_UNLIT "the fan is drawn unlit (slides 33-38): lights and materials change nothing"


/* The scene's name (HUD, --stats, the export's header) says what the
 * keys made of it: "point, brass". */
static void rename_scene(sl_lab *lab)
{
    const char *lights =
        lab->s.light_setup >= 0 ? light_setups[lab->s.light_setup].preset : lab->start.scene.name;
    char *name = lab->s.scene.name;
    sl_scene preset;
    if (lab->s.material >= 0 && strcmp(sl_material_at(lab->s.material)->name, lights) == 0)
        /* t then T: back to the scene's own material ("lecture, lecture"
         * read as a stutter). */
        snprintf(name, SL_SCENE_NAME_MAX, "%s", lights);
    else if (lab->s.material >= 0)
        snprintf(name, SL_SCENE_NAME_MAX, "%.30s, %.30s", lights,
                 sl_material_at(lab->s.material)->name);
    else if (lab->s.light_setup >= 0 && sl_scene_preset(lights, &preset) &&
             memcmp(&preset.material, &lab->s.scene.material, sizeof preset.material) != 0)
        /* The lights are the preset's, the material the scene's: l to the
         * lecture's light in --scene point said "scene lecture" over the
         * point scene's material. */
        snprintf(name, SL_SCENE_NAME_MAX, "light %.20s, material %.20s", lights,
                 lab->start.scene.name);
    else
        snprintf(name, SL_SCENE_NAME_MAX, "%s", lights);
}

static void set_lights(sl_lab *lab, int i)
{
    sl_scene p;
    sl_scene_preset(light_setups[i].preset, &p);
    sl_scene *s = &lab->s.scene;
    /* The light type changes; the material, object and scaling stay. */
    memcpy(s->lights, p.lights, sizeof s->lights);
    memcpy(s->model_ambient, p.model_ambient, sizeof s->model_ambient);
    s->local_viewer = p.local_viewer;
    s->two_side = p.two_side;
    s->lighting = true;
    lab->s.light_setup = i;
    rename_scene(lab);
}

static const char *move_light(sl_lab *lab, int axis, float step)
{
    sl_light *l = &lab->s.scene.lights[0];
    if (!l->enabled)
        return "light 0 is off: l picks a light";
    float v = clampf(l->position[axis] + step, -SL_LAB_LIGHT_MOVE_MAX, SL_LAB_LIGHT_MOVE_MAX);
    /* A directional light needs a direction: (0,0,0,0) is none. */
    if (l->position[3] == 0.0f && v == 0.0f && l->position[1 - axis] == 0.0f &&
        l->position[2] == 0.0f)
        return "a directional light needs a direction";
    if (v == l->position[axis])
        return "the light is at the edge of its range";
    l->position[axis] = v;
    return NULL;
}

static sl_action redraw(const char *message)
{
    sl_action a = {SL_ACT_REDRAW, message};
    return a;
}

sl_action sl_key_light_setup(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    set_lights(lab, cycle(lab->s.light_setup, setup_shown(lab), LIGHT_SETUPS, key == 'l' ? 1 : -1));
    return redraw(light_setups[lab->s.light_setup].message);
}

sl_action sl_key_material(sl_lab *lab, int key)
{
    sl_state *st = &lab->s;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    st->material = cycle(st->material, material_shown(&st->scene), sl_material_count(),
                         key == 't' ? 1 : -1);
    const sl_material_preset *m = sl_material_at(st->material);
    st->scene.material = m->material;
    rename_scene(lab);
    return redraw(m->name);
}

sl_action sl_key_ambient(sl_lab *lab, int key)
{
    sl_scene *s = &lab->s.scene;
    float step = key == 'a' ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    if (s->lights[0].enabled) {
        bool moved = nudge(s->lights[0].ambient, step);
        return redraw(said_intensity(lab, "light 0's GL_AMBIENT", s->lights[0].ambient, moved,
                                     step > 0, NULL));
    }
    bool moved = nudge(s->model_ambient, step);
    return redraw(said_intensity(lab, "light 0 is off: GL_LIGHT_MODEL_AMBIENT", s->model_ambient,
                                 moved, step > 0, NULL));
}

sl_action sl_key_diffuse_specular(sl_lab *lab, int key)
{
    sl_light *l0 = &lab->s.scene.lights[0];
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    if (!l0->enabled)
        return redraw("light 0 is off: l picks a light");
    bool diffuse = key == 'd' || key == 'D', up = key == 'd' || key == 'x';
    float *term = diffuse ? l0->diffuse : l0->specular;
    bool moved = nudge(term, up ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP);
    return redraw(said_intensity(lab, diffuse ? "light 0's GL_DIFFUSE" : "light 0's GL_SPECULAR",
                                 term, moved, up, diffuse ? NULL : specular_hidden(&lab->s.scene)));
}

sl_action sl_key_shininess(sl_lab *lab, int key)
{
    sl_material *m = &lab->s.scene.material;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    float before = m->shininess;
    m->shininess = clampf(m->shininess + (key == 'n' ? SL_LAB_SHININESS_STEP
                                                     : -SL_LAB_SHININESS_STEP),
                          0.0f, 128.0f);
    if (m->shininess == before)
        return redraw(key == 'n' ? "shininess is at GL's maximum, 128"
                                 : "shininess is at GL's minimum, 0");
    /* The exponent shapes the highlight only (slide 19's alpha). */
    return redraw(specular_hidden(&lab->s.scene));
}

sl_action sl_key_local_viewer(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    bool *lv = &lab->s.scene.local_viewer;
    *lv = !*lv;
    /* Only the specular term uses v (slide 7): h = normalize(l + v). */
    const char *hidden = specular_hidden(&lab->s.scene);
    if (hidden)
        return redraw(hidden);
    return redraw(*lv ? "GL_LIGHT_MODEL_LOCAL_VIEWER true: v runs from each vertex to the eye, "
                        "so the highlight shifts (slide 7)"
                      : "GL_LIGHT_MODEL_LOCAL_VIEWER false: v = (0, 0, 1) at every vertex, a "
                        "viewer infinitely far (GL's default)");
}

sl_action sl_key_move_light(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    switch (key) {
    case SL_KEY_SHIFT_LEFT: return redraw(move_light(lab, 0, -SL_LAB_LIGHT_MOVE_STEP));
    case SL_KEY_SHIFT_RIGHT: return redraw(move_light(lab, 0, SL_LAB_LIGHT_MOVE_STEP));
    case SL_KEY_SHIFT_UP: return redraw(move_light(lab, 1, SL_LAB_LIGHT_MOVE_STEP));
    default: return redraw(move_light(lab, 1, -SL_LAB_LIGHT_MOVE_STEP));
    }
}

sl_action sl_key_normalization(sl_lab *lab, int key)
{
    (void)key;
    sl_state *st = &lab->s;
    if (is_fan(lab))
        return redraw("the fan has no normals (slides 33-38): the normalization lesson is the "
                      "sphere's");
    st->norm_case = cycle(st->norm_case, -1, NORM_CASES, 1);
    memcpy(st->scene.scale, norm_cases[st->norm_case].scale, sizeof st->scene.scale);
    st->scene.normalize = norm_cases[st->norm_case].mode;
    return redraw(norm_cases[st->norm_case].message);
}

const char *sl_light_setup_name(int i)
{
    return i >= 0 && i < LIGHT_SETUPS ? light_setups[i].preset : NULL;
}

int sl_norm_case_count(void)
{
    return NORM_CASES;
}
