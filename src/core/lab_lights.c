/* lab_lights.c - the light and material keys (see lab_lights.h).
 *
 * Pure state changes like the rest of the key handler; each key keeps
 * every value inside what GL accepts (colours in [0,1] by habit,
 * shininess in [0,128], positions finite and a direction never zero), so
 * no key sequence can reach a state sl_scene_validate refuses. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shading/lab_lights.h"
#include "shading/materials.h"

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

/* Adds step to the RGB of a colour, each channel kept in [0,1]. */
static void nudge(float *rgba, float step)
{
    for (int i = 0; i < 3; i++)
        rgba[i] = clampf(rgba[i] + step, 0.0f, 1.0f);
}

static int cycle(int i, int count, int dir)
{
    if (i < 0)
        return dir > 0 ? 0 : count - 1;
    return ((i + dir) % count + count) % count;
}

/* The scene's name (HUD, --stats, the export's header) says what the
 * keys made of it: "point, brass". */
static void rename_scene(sl_lab *lab)
{
    const char *lights =
        lab->s.light_setup >= 0 ? light_setups[lab->s.light_setup].preset : lab->start.scene.name;
    char *name = lab->s.scene.name;
    if (lab->s.material >= 0)
        snprintf(name, SL_SCENE_NAME_MAX, "%.30s, %.30s", lights,
                 sl_material_at(lab->s.material)->name);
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
    set_lights(lab, cycle(lab->s.light_setup, LIGHT_SETUPS, key == 'l' ? 1 : -1));
    return redraw(light_setups[lab->s.light_setup].message);
}

sl_action sl_key_material(sl_lab *lab, int key)
{
    sl_state *st = &lab->s;
    st->material = cycle(st->material, sl_material_count(), key == 't' ? 1 : -1);
    const sl_material_preset *m = sl_material_at(st->material);
    st->scene.material = m->material;
    rename_scene(lab);
    return redraw(m->name);
}

sl_action sl_key_ambient(sl_lab *lab, int key)
{
    sl_scene *s = &lab->s.scene;
    float step = key == 'a' ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP;
    if (s->lights[0].enabled) {
        nudge(s->lights[0].ambient, step);
        return redraw(NULL);
    }
    nudge(s->model_ambient, step);
    return redraw("light 0 is off: the global ambient changed");
}

sl_action sl_key_diffuse_specular(sl_lab *lab, int key)
{
    sl_light *l0 = &lab->s.scene.lights[0];
    if (!l0->enabled)
        return redraw("light 0 is off: l picks a light");
    nudge(key == 'd' || key == 'D' ? l0->diffuse : l0->specular,
          key == 'd' || key == 'x' ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP);
    return redraw(NULL);
}

sl_action sl_key_shininess(sl_lab *lab, int key)
{
    sl_material *m = &lab->s.scene.material;
    m->shininess = clampf(m->shininess + (key == 'n' ? SL_LAB_SHININESS_STEP
                                                     : -SL_LAB_SHININESS_STEP),
                          0.0f, 128.0f);
    return redraw(NULL);
}

sl_action sl_key_move_light(sl_lab *lab, int key)
{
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
    st->norm_case = cycle(st->norm_case, NORM_CASES, 1);
    memcpy(st->scene.scale, norm_cases[st->norm_case].scale, sizeof st->scene.scale);
    st->scene.normalize = norm_cases[st->norm_case].mode;
    return redraw(norm_cases[st->norm_case].message);
}
