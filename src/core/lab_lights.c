/* lab_lights.c - issue 4's keys for lights and materials (see lab.h).
 *
 * Pure state changes like the rest of the key handler; each key keeps
 * every value inside what GL accepts (colours in [0,1] by habit,
 * shininess in [0,128], positions finite and a direction never zero), so
 * no key sequence can reach a state sl_scene_validate refuses. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shading/lab.h"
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
        lab->light_setup >= 0 ? light_setups[lab->light_setup].preset : lab->start_scene.name;
    if (lab->material >= 0)
        snprintf(lab->scene.name, sizeof lab->scene.name, "%.30s, %.30s", lights,
                 sl_material_at(lab->material)->name);
    else
        snprintf(lab->scene.name, sizeof lab->scene.name, "%s", lights);
}

static void set_lights(sl_lab *lab, int i)
{
    sl_scene p;
    sl_scene_preset(light_setups[i].preset, &p);
    sl_scene *s = &lab->scene;
    /* The light type changes; the material, object and scaling stay. */
    memcpy(s->lights, p.lights, sizeof s->lights);
    memcpy(s->model_ambient, p.model_ambient, sizeof s->model_ambient);
    s->local_viewer = p.local_viewer;
    s->two_side = p.two_side;
    s->lighting = true;
    lab->light_setup = i;
    rename_scene(lab);
}

static const char *move_light(sl_lab *lab, int axis, float step)
{
    sl_light *l = &lab->scene.lights[0];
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

bool sl_lab_lights_key(sl_lab *lab, int key, const char **message)
{
    sl_scene *s = &lab->scene;
    sl_light *l0 = &s->lights[0];
    *message = NULL;
    switch (key) {
    case 'l': case 'L':
        set_lights(lab, cycle(lab->light_setup, LIGHT_SETUPS, key == 'l' ? 1 : -1));
        *message = light_setups[lab->light_setup].message;
        return true;
    case 't': case 'T': {
        lab->material = cycle(lab->material, sl_material_count(), key == 't' ? 1 : -1);
        const sl_material_preset *m = sl_material_at(lab->material);
        s->material = m->material;
        rename_scene(lab);
        *message = m->name;
        return true;
    }
    case 'a': case 'A': {
        float step = key == 'a' ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP;
        if (l0->enabled) {
            nudge(l0->ambient, step);
        } else {
            nudge(s->model_ambient, step);
            *message = "light 0 is off: the global ambient changed";
        }
        return true;
    }
    case 'd': case 'D': case 'x': case 'X':
        if (!l0->enabled) {
            *message = "light 0 is off: l picks a light";
            return true;
        }
        nudge(key == 'd' || key == 'D' ? l0->diffuse : l0->specular,
              key == 'd' || key == 'x' ? SL_LAB_INTENSITY_STEP : -SL_LAB_INTENSITY_STEP);
        return true;
    case 'n': case 'N':
        s->material.shininess = clampf(s->material.shininess + (key == 'n' ? SL_LAB_SHININESS_STEP
                                                                           : -SL_LAB_SHININESS_STEP),
                                       0.0f, 128.0f);
        return true;
    case SL_KEY_SHIFT_LEFT:
        *message = move_light(lab, 0, -SL_LAB_LIGHT_MOVE_STEP);
        return true;
    case SL_KEY_SHIFT_RIGHT:
        *message = move_light(lab, 0, SL_LAB_LIGHT_MOVE_STEP);
        return true;
    case SL_KEY_SHIFT_UP:
        *message = move_light(lab, 1, SL_LAB_LIGHT_MOVE_STEP);
        return true;
    case SL_KEY_SHIFT_DOWN:
        *message = move_light(lab, 1, -SL_LAB_LIGHT_MOVE_STEP);
        return true;
    case 'o':
        lab->norm_case = cycle(lab->norm_case, NORM_CASES, 1);
        memcpy(s->scale, norm_cases[lab->norm_case].scale, sizeof s->scale);
        s->normalize = norm_cases[lab->norm_case].mode;
        *message = norm_cases[lab->norm_case].message;
        return true;
    case 'g':
        lab->glcalls = !lab->glcalls;
        return true;
    case 'z':
        lab->gizmo = !lab->gizmo;
        return true;
    default:
        return false;
    }
}
