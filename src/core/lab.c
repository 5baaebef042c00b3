/* lab.c - the lab's state and pure key handler (see lab.h). */
#include "shading/lab.h"

#include <math.h>
#include <string.h>

static const char *const mode_names[SL_MODE_COUNT] = {"flat", "interpolate", "subdivide",
                                                       "reference", "error"};

bool sl_mode_is_geometry(sl_mode m)
{
    return m == SL_MODE_FLAT || m == SL_MODE_INTERPOLATE || m == SL_MODE_SUBDIVIDE;
}

const char *sl_mode_name(sl_mode m)
{
    return m >= 0 && m < SL_MODE_COUNT ? mode_names[m] : "?";
}

bool sl_mode_parse(const char *name, sl_mode *out)
{
    for (int i = 0; i < SL_MODE_COUNT; i++) {
        if (strcmp(name, mode_names[i]) == 0) {
            *out = (sl_mode)i;
            return true;
        }
    }
    return false;
}

const char *sl_mode_list(void)
{
    return "flat, interpolate, subdivide, reference, error";
}

void sl_lab_init(sl_lab *lab)
{
    memset(lab, 0, sizeof *lab);
    lab->mode = SL_MODE_FLAT;
    lab->compared = SL_MODE_SUBDIVIDE;
    lab->depth = SL_LAB_DEFAULT_DEPTH;
    lab->max_depth = SL_LAB_MAX_DEPTH;
    lab->hud = true;
    lab->light_setup = -1;
    lab->material = -1;
    sl_scene_preset("lecture", &lab->scene);
    lab->start_scene = lab->scene;
}

void sl_lab_set_scene(sl_lab *lab, const sl_scene *scene)
{
    lab->scene = *scene;
    lab->start_scene = *scene;
}

/* Keep in step with sl_lab_key's switch below (test_lab_keys checks). */
static const sl_key_info key_table[] = {
    {'1', "1", "flat: face normals"},
    {'2', "2", "interpolate: Gouraud"},
    {'3', "3", "subdivide: depth d"},
    {'4', "4", "reference: per-pixel Phong"},
    {'5', "5", "error: heat map vs reference"},
    {'m', "m", "next mode"},
    {'+', "+", "deeper subdivision"},
    {'=', "=", "deeper subdivision"},
    {'-', "-", "shallower subdivision"},
    {SL_KEY_LEFT, "Left", "turn about y"},
    {SL_KEY_RIGHT, "Right", "turn about y"},
    {SL_KEY_UP, "Up", "turn about x"},
    {SL_KEY_DOWN, "Down", "turn about x"},
    {'p', "p", "fill / line polygons"},
    {'r', "r", "reset the view and scene"},
    {'c', "c", "compare all modes"},
    {'e', "e", "error figures in the HUD"},
    {'l', "l", "next light type"},
    {'L', "L", "previous light type"},
    {'t', "t", "next material"},
    {'T', "T", "previous material"},
    {'a', "a", "light ambient up"},
    {'A', "A", "light ambient down"},
    {'d', "d", "light diffuse up"},
    {'D', "D", "light diffuse down"},
    {'x', "x", "light specular up"},
    {'X', "X", "light specular down"},
    {'n', "n", "shininess up"},
    {'N', "N", "shininess down"},
    {SL_KEY_SHIFT_LEFT, "S-Left", "move the light"},
    {SL_KEY_SHIFT_RIGHT, "S-Right", "move the light"},
    {SL_KEY_SHIFT_UP, "S-Up", "move the light"},
    {SL_KEY_SHIFT_DOWN, "S-Down", "move the light"},
    {'o', "o", "normalization lesson"},
    {'g', "g", "GL calls of the frame"},
    {'z', "z", "light gizmo"},
    {'h', "h", "this help"},
    {'s', "s", "save a screenshot"},
    {'q', "q", "quit"},
    {SL_KEY_ESC, "Esc", "quit"},
};

const sl_key_info *sl_lab_keys(size_t *count)
{
    *count = sizeof key_table / sizeof key_table[0];
    return key_table;
}

float sl_wrap_degrees(float deg)
{
    if (!isfinite(deg))
        return 0.0f;
    float r = fmodf(deg, 360.0f);
    if (r < 0.0f)
        r += 360.0f;
    /* fmodf of a tiny negative number plus 360 rounds to 360 itself. */
    return r >= 360.0f ? 0.0f : r;
}

static sl_action act(unsigned flags, const char *message)
{
    sl_action a = {flags, message};
    return a;
}

/* Leaving a geometry mode for the reference or error view makes it the
 * one the error view compares: "how far is what I just saw". */
static void set_mode(sl_lab *lab, sl_mode next)
{
    if (sl_mode_is_geometry(lab->mode) && !sl_mode_is_geometry(next))
        lab->compared = lab->mode;
    lab->mode = next;
}

sl_action sl_lab_key(sl_lab *lab, int key)
{
    switch (key) {
    case '1': case '2': case '3': case '4': case '5':
        set_mode(lab, (sl_mode)(key - '1'));
        return act(SL_ACT_REDRAW, NULL);
    case 'm':
        set_mode(lab, (sl_mode)((lab->mode + 1) % SL_MODE_COUNT));
        return act(SL_ACT_REDRAW, NULL);
    case '+': case '=':
        if (lab->depth >= lab->max_depth)
            return act(SL_ACT_REDRAW, "depth is at its cap");
        lab->depth++;
        return act(SL_ACT_REDRAW, NULL);
    case '-':
        if (lab->depth <= 0)
            return act(SL_ACT_REDRAW, "depth is already 0");
        lab->depth--;
        return act(SL_ACT_REDRAW, NULL);
    case SL_KEY_RIGHT:
        lab->rot_y = sl_wrap_degrees(lab->rot_y + SL_LAB_ROTATE_STEP);
        return act(SL_ACT_REDRAW, NULL);
    case SL_KEY_LEFT:
        lab->rot_y = sl_wrap_degrees(lab->rot_y - SL_LAB_ROTATE_STEP);
        return act(SL_ACT_REDRAW, NULL);
    case SL_KEY_DOWN:
        lab->rot_x = sl_wrap_degrees(lab->rot_x + SL_LAB_ROTATE_STEP);
        return act(SL_ACT_REDRAW, NULL);
    case SL_KEY_UP:
        lab->rot_x = sl_wrap_degrees(lab->rot_x - SL_LAB_ROTATE_STEP);
        return act(SL_ACT_REDRAW, NULL);
    case 'p':
        lab->line = !lab->line;
        return act(SL_ACT_REDRAW, NULL);
    case 'r': {
        /* Reset the picture, not the window's choices of overlay or cap. */
        sl_lab keep = *lab;
        sl_lab_init(lab);
        lab->max_depth = keep.max_depth;
        lab->hud = keep.hud;
        lab->compare = keep.compare;
        lab->error_hud = keep.error_hud;
        lab->glcalls = keep.glcalls;
        lab->gizmo = keep.gizmo;
        sl_lab_set_scene(lab, &keep.start_scene);
        return act(SL_ACT_REDRAW, NULL);
    }
    case 'h':
        lab->help = !lab->help;
        return act(SL_ACT_REDRAW, NULL);
    case 'e':
        lab->error_hud = !lab->error_hud;
        return act(SL_ACT_REDRAW, NULL);
    case 'c':
        lab->compare = !lab->compare;
        return act(SL_ACT_REDRAW, NULL);
    case 's':
        return act(SL_ACT_SAVE, NULL);
    case 'q': case SL_KEY_ESC:
        return act(SL_ACT_QUIT, NULL);
    default: {
        const char *message = NULL;
        if (sl_lab_lights_key(lab, key, &message))
            return act(SL_ACT_REDRAW, message);
        return act(SL_ACT_NONE, NULL);
    }
    }
}
