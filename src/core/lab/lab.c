/* lab.c - the lab's state, its key table and the pure key handler (see lab.h). */
#include "core/lab/lab.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/state/frame.h"
#include "core/lab/keys/lab_lessons.h"
#include "core/lab/keys/lab_lights.h"
#include "core/lab/keys/lab_mesh_keys.h"
#include "core/lab/keys/lab_view.h"
#include "core/lab/panel.h"
#include "core/lab/plate.h"
#include "core/lab/tour.h"
#include "core/lab/exercise.h"
#include "core/light/reference.h"

static sl_action act(unsigned flags, const char *message)
{
    sl_action a = {flags, message};
    return a;
}

static sl_action redraw(const char *message)
{
    return act(SL_ACT_REDRAW, message);
}

/* Leaving a geometry mode for the reference or error view makes it the
 * one the error view compares: "how far is what I just saw". */
static void set_mode(sl_state *s, sl_mode next)
{
    if (sl_mode_is_geometry(s->mode) && !sl_mode_is_geometry(next))
        s->compared = s->mode;
    s->mode = next;
}

/* --- the handlers of the view keys ------------------------------------ */

/* Why the reference and error views refuse the scene, or NULL when it
 * has them: both are per-pixel Phong of the unit sphere (reference.h), so
 * a scene without one would show as it is under their names. */
static const char *no_reference_because(const sl_lab *lab)
{
    if (sl_reference_supports(&lab->s.scene))
        return NULL;
    if (lab->s.scene.object == SL_OBJECT_FAN)
        return "the fan is not a sphere: the reference models the sphere (mode unchanged)";
    return "a scale of 0 flattens the sphere the reference models (mode unchanged)";
}

static sl_action key_next_mode(sl_lab *lab, int key)
{
    (void)key;
    sl_mode next = (sl_mode)((lab->s.mode + 1) % SL_MODE_COUNT);
    /* Past the per-pixel views where the scene has no reference, as 4
     * and 5 refuse them. */
    bool skipped = false;
    while (!sl_mode_is_geometry(next) && no_reference_because(lab)) {
        next = (sl_mode)((next + 1) % SL_MODE_COUNT);
        skipped = true;
    }
    set_mode(&lab->s, next);
    if (!skipped)
        return redraw(NULL);
    return redraw(lab->s.scene.object == SL_OBJECT_FAN
                      ? "m skips reference and error: the fan is not a sphere"
                      : "m skips reference and error: a scale of 0 flattens the sphere");
}

static sl_action key_depth(sl_lab *lab, int key)
{
    int *d = &lab->s.depth;
    if (key == '-') {
        if (*d <= 0)
            return redraw("depth is already 0");
        --*d;
    } else {
        if (*d >= lab->max_depth)
            return redraw("depth is at its cap");
        char why[160];
        if (!sl_subdivision_depth_ok(lab->s.subdivision, *d + 1, lab->max_depth, why,
                                     sizeof why)) {
            snprintf(lab->said, sizeof lab->said, "%s", why);
            return redraw(lab->said);
        }
        ++*d;
    }
    /* The depth is the state's even where this mode draws the 20 faces:
     * say so, or + and - look broken (the HUD shows both depths). */
    if (lab->s.scene.object == SL_OBJECT_FAN)
        return redraw("depth changed for the sphere: the fan has no depth");
    if (sl_frame_for(lab, lab->s.mode).adaptive)
        return redraw("depth changed for the uniform mesh: the adaptive one refines itself "
                      "(M: pushed)");
    if (sl_frame_for(lab, lab->s.mode).depth != *d)
        return redraw("depth changed: subdivide mode draws it, this mode the 20 faces");
    return redraw(NULL);
}

static sl_action key_turn(sl_lab *lab, int key)
{
    sl_state *s = &lab->s;
    switch (key) {
    case SL_KEY_RIGHT: s->rot_y = sl_wrap_degrees(s->rot_y + SL_LAB_ROTATE_STEP); break;
    case SL_KEY_LEFT: s->rot_y = sl_wrap_degrees(s->rot_y - SL_LAB_ROTATE_STEP); break;
    case SL_KEY_DOWN: s->rot_x = sl_wrap_degrees(s->rot_x + SL_LAB_ROTATE_STEP); break;
    default: s->rot_x = sl_wrap_degrees(s->rot_x - SL_LAB_ROTATE_STEP); break;
    }
    return redraw(NULL);
}

/* Up and Down change the panel's selected number while the panel shows
 * one (panel.h); otherwise they turn the model and Shift+Up / Shift+Down
 * move light 0. */
static sl_action key_up_down(sl_lab *lab, int key)
{
    if (sl_panel_editing(lab))
        return sl_panel_key_change(lab, key);
    if (key == SL_KEY_UP || key == SL_KEY_DOWN)
        return key_turn(lab, key);
    return sl_key_move_light(lab, key);
}

static sl_action key_polygon(sl_lab *lab, int key)
{
    (void)key;
    lab->s.line = !lab->s.line;
    return redraw(NULL);
}

/* The picture returns to where it started; the overlays and the depth
 * cap are the window's choices and stay. */
static sl_action key_reset(sl_lab *lab, int key)
{
    (void)key;
    lab->s = lab->start;
    return redraw(NULL);
}

static sl_action key_toggle(sl_lab *lab, int key)
{
    sl_overlays *o = &lab->ov;
    if (key == 'c' && sl_exercise_refuses_compare(lab))
        return redraw(sl_exercise_refuses_compare(lab));
    bool *flag = key == 'h' ? &o->help
                 : key == 'c' ? &o->compare
                 : key == 'e' ? &o->error_hud
                 : key == 'g' ? &o->glcalls
                              : &o->gizmo;
    *flag = !*flag;
    /* The error figures and the GL calls are one picture's: the compare
     * view shows neither (its error cell is the heat map), so the key
     * says when they will show instead of doing nothing silently. */
    if (o->compare && !o->plate && key == 'e')
        return redraw(o->error_hud ? "error figures on: they are one picture's, shown when c "
                                     "leaves the compare view (its error cell is the heat map)"
                                   : "error figures off");
    if (o->compare && !o->plate && key == 'g')
        return redraw(o->glcalls ? "GL-call panel on: it lists one picture's calls, shown "
                                   "when c leaves the compare view"
                                 : "GL-call panel off");
    /* The marks are small and yellow: the key says what to look for. */
    if (key == 'z')
        return redraw(o->gizmo ? "light gizmo on, in yellow: a cross at a point light, an arrow "
                                 "along a directional one (a ring where it points at you), a "
                                 "spotlight's cone"
                               : "light gizmo off");
    return redraw(NULL);
}

/* C: the next compare set, the compare view on.  Each set's message says
 * what its cells show (compare_cells.h). */
static sl_action key_compare_set(sl_lab *lab, int key)
{
    (void)key;
    if (sl_exercise_refuses_compare(lab))
        return redraw(sl_exercise_refuses_compare(lab));
    sl_overlays *o = &lab->ov;
    o->compare_set = o->compare ? (sl_compare_set)((o->compare_set + 1) % SL_COMPARE_SET_COUNT)
                                : SL_COMPARE_MODES;
    o->compare = true;
    switch (o->compare_set) {
    case SL_COMPARE_VIEWER:
        /* Only the specular term uses v (slide 7): without a highlight the
         * two cells are the same picture, so the message says why. */
        if (sl_no_specular(&lab->s.scene)) {
            snprintf(lab->said, sizeof lab->said, "compare: the local viewer off and on look "
                     "alike here: %s", sl_no_specular(&lab->s.scene));
            return redraw(lab->said);
        }
        return redraw("compare: the local viewer off and on, the eye 6 units away (slide 7's v)");
    case SL_COMPARE_NORMALIZE:
        return redraw("compare: the seven normalization cases of slides 43-45");
    case SL_COMPARE_SHADING:
        return redraw("compare: flat, Gouraud and Phong on the same sphere (slide 49)");
    default:
        return redraw("compare: every mode");
    }
}

static sl_action key_save(sl_lab *lab, int key)
{
    (void)lab;
    (void)key;
    return act(SL_ACT_SAVE, NULL);
}

static sl_action key_quit(sl_lab *lab, int key)
{
    (void)lab;
    (void)key;
    return act(SL_ACT_QUIT, NULL);
}

/* A key the table lacks: said once per key, then quiet (the student
 * has read where the keys are); nothing else changes.  Every special key
 * (SL_KEY_*) is bound, so only printable ones are named; other codes
 * never come from a keyboard and stay silent.  Space is spelt as --keys
 * spells it (keys.c, which includes this module's header). */
static sl_action unbound(sl_lab *lab, int key)
{
    char name[16];
    if (key < 0x20 || key > 0x7e)
        return act(SL_ACT_NONE, NULL);
    if (key == ' ')
        snprintf(name, sizeof name, "<space>");
    else
        snprintf(name, sizeof name, "%c", key);
    unsigned char bit = (unsigned char)(1u << (key & 7));
    if (lab->told[key >> 3] & bit)
        return act(SL_ACT_NONE, NULL);
    lab->told[key >> 3] |= bit;
    snprintf(lab->said, sizeof lab->said, "no key %s: h lists the keys", name);
    return act(SL_ACT_NONE, lab->said);
}

/* Shift+Tab's keys as each platform delivers them: X11 sends Shift+Tab as
 * ISO_Left_Tab, which freeglut passes to no callback, so the GLUT shell
 * takes Ctrl+Tab too (glut_shell.c); Windows and the browser deliver
 * Shift+Tab itself, and Ctrl+Tab not at all (Windows makes no character
 * of it, seen under Wine; a browser switches its tabs). */
#if defined(_WIN32) || defined(__EMSCRIPTEN__)
#define SL_BACK_TAB_KEYS "S-Tab"
#else
#define SL_BACK_TAB_KEYS "S-Tab C-Tab"
#endif

/* Every key but the mode keys (mode.h), in the order the help lists
 * them. */
static const sl_key_info key_table[] = {
    {'m', "m", "next mode", key_next_mode},
    {'+', "+", "deeper subdivision", key_depth},
    {'=', "=", "deeper subdivision", key_depth},
    {'-', "-", "shallower subdivision", key_depth},
    /* How the subdivided mesh is made, beside the depth keys; one text for
     * the three, so the help lists them in one row. */
    {'V', "V", "normals, midpoints, solid", sl_key_normals},
    {'M', "M", "normals, midpoints, solid", sl_key_subdivision},
    {'S', "S", "normals, midpoints, solid", sl_key_solid},
    {SL_KEY_LEFT, "Left", "turn about y", key_turn},
    {SL_KEY_RIGHT, "Right", "turn about y", key_turn},
    {SL_KEY_UP, "Up", "turn about x (a panel number: change it)", key_up_down},
    {SL_KEY_DOWN, "Down", "turn about x (a panel number: change it)", key_up_down},
    {SL_KEY_CTRL_LEFT, "C-Left", "turn about y by 1 degree", sl_key_turn_fine},
    {SL_KEY_CTRL_RIGHT, "C-Right", "turn about y by 1 degree", sl_key_turn_fine},
    {SL_KEY_CTRL_UP, "C-Up", "turn about x by 1 degree", sl_key_turn_fine},
    {SL_KEY_CTRL_DOWN, "C-Down", "turn about x by 1 degree", sl_key_turn_fine},
    {'p', "p", "fill / line polygons", key_polygon},
    {'r', "r", "reset the view and scene", key_reset},
    /* One text for the pair: the help and the README list them in one row. */
    {'c', "c", "compare view, next set", key_toggle},
    {'C', "C", "compare view, next set", key_compare_set},
    {'e', "e", "error figures in the HUD", key_toggle},
    {'l', "l", "next light type", sl_key_light_setup},
    {'L', "L", "previous light type", sl_key_light_setup},
    {'t', "t", "next material", sl_key_material},
    {'T', "T", "previous material", sl_key_material},
    {'a', "a", "light ambient up", sl_key_ambient},
    {'A', "A", "light ambient down", sl_key_ambient},
    {'d', "d", "light diffuse up", sl_key_diffuse_specular},
    {'D', "D", "light diffuse down", sl_key_diffuse_specular},
    {'x', "x", "light specular up", sl_key_diffuse_specular},
    {'X', "X", "light specular down", sl_key_diffuse_specular},
    {'n', "n", "shininess up", sl_key_shininess},
    {'N', "N", "shininess down", sl_key_shininess},
    {'F', "F", "local viewer on / off", sl_key_local_viewer},
    {SL_KEY_SHIFT_LEFT, "S-Left", "move the light", sl_key_move_light},
    {SL_KEY_SHIFT_RIGHT, "S-Right", "move the light", sl_key_move_light},
    {SL_KEY_SHIFT_UP, "S-Up", "move the light", key_up_down},
    {SL_KEY_SHIFT_DOWN, "S-Down", "move the light", key_up_down},
    {'o', "o", "normalization lesson", sl_key_normalization},
    {SL_KEY_PAGE_DOWN, "PgDn", "next step of the tour", sl_key_tour},
    {SL_KEY_PAGE_UP, "PgUp", "previous step of the tour", sl_key_tour},
    {SL_KEY_EXERCISE_NEXT, ".", "next exercise", sl_key_exercise},
    {SL_KEY_EXERCISE_PREV, ",", "previous exercise", sl_key_exercise},
    {SL_KEY_EXERCISE_HINT, "H", "the exercise's next hint", sl_key_exercise},
    {'v', "v", "ortho / perspective camera", sl_key_projection},
    {'[', "[", "orbit the camera about y", sl_key_orbit},
    {']', "]", "orbit the camera about y", sl_key_orbit},
    {'{', "{", "orbit the camera about x", sl_key_orbit},
    {'}', "}", "orbit the camera about x", sl_key_orbit},
    {'f', "f", "light frame world/eye/model", sl_key_light_frame},
    {'i', "i", "lighting on / off", sl_key_lighting},
    {'j', "j", "select the next light", sl_key_select_light},
    {'J', "J", "selected light on / off", sl_key_toggle_light},
    {'y', "y", "spot cutoff wider", sl_key_spot_cutoff},
    {'Y', "Y", "spot cutoff narrower", sl_key_spot_cutoff},
    {'u', "u", "spot exponent up", sl_key_spot_exponent},
    {'U', "U", "spot exponent down", sl_key_spot_exponent},
    {'b', "b", "turn the spot direction", sl_key_spot_turn},
    {'B', "B", "turn the spot direction", sl_key_spot_turn},
    {'k', "k", "next attenuation a b c", sl_key_attenuation},
    {'w', "w", "w: point / directional", sl_key_w},
    {'E', "E", "emission on / off", sl_key_emission},
    {'W', "W", "cut open, then two-sided", sl_key_cut_open},
    {'K', "K", "back material (GL_BACK) own / front's", sl_key_back_material},
    {'O', "O", "light 0 in motion", sl_key_light_orbit},
    {'g', "g", "GL calls of the frame", key_toggle},
    {SL_KEY_TAB, "Tab", "select a panel number (S-Up S-Down: finely)", sl_panel_key_select},
    {SL_KEY_SHIFT_TAB, SL_BACK_TAB_KEYS, "select a panel number (S-Up S-Down: finely)", sl_panel_key_select},
    {'P', "P", "material plate (click picks)", sl_key_plate},
    {'z', "z", "light gizmo", key_toggle},
    {'>', ">", "text size 1-4, then auto", sl_key_text_scale},
    {'h', "h", "this help", key_toggle},
    {'s', "s", "save a screenshot", key_save},
    {'q', "q", "quit", key_quit},
    {SL_KEY_ESC, "Esc", "quit", key_quit},
};

const sl_key_info *sl_lab_keys(size_t *count)
{
    *count = sizeof key_table / sizeof key_table[0];
    return key_table;
}

const char *sl_lab_key_words(int key, char *buf, size_t size)
{
    for (size_t i = 0; i < sizeof key_table / sizeof key_table[0]; i++) {
        if (key_table[i].key == key) {
            snprintf(buf, size, "%s (%s)", key_table[i].name, key_table[i].what);
            return buf;
        }
    }
    snprintf(buf, size, "code %d", key);
    return buf;
}

size_t sl_lab_help(sl_help_row *rows, size_t max)
{
    size_t n = 0;
    for (int m = 0; m < SL_MODE_COUNT && n < max; m++, n++) {
        const sl_mode_info *i = sl_mode_at((sl_mode)m);
        snprintf(rows[n].keys, sizeof rows[n].keys, "%c", i->key);
        rows[n].what = i->help;
    }
    size_t count;
    const sl_key_info *k = sl_lab_keys(&count);
    for (size_t i = 0; i < count; i++) {
        if (n > 0 && strcmp(rows[n - 1].what, k[i].what) == 0) {
            size_t len = strlen(rows[n - 1].keys);
            snprintf(rows[n - 1].keys + len, sizeof rows[0].keys - len, " %s", k[i].name);
            continue;
        }
        if (n == max)
            break;
        snprintf(rows[n].keys, sizeof rows[n].keys, "%s", k[i].name);
        rows[n++].what = k[i].what;
    }
#ifdef SL_HELP_BROWSER_NOTE
    /* The page's one line on what it does differently (README, "In a
     * browser"); web/CMakeLists.txt defines the macro. */
    if (n < max) {
        snprintf(rows[n].keys, sizeof rows[n].keys, "web");
        rows[n++].what = "the page draws through WebGL (lines and the error view's heat map "
                         "differ a little from GL: README); C-o, or a file dropped on the page, "
                         "opens a scene, saved state, tour or exercises";
    }
#endif
    return n;
}

static sl_action lab_key(sl_lab *lab, int key)
{
    sl_mode m;
    if (sl_mode_for_key(key, &m)) {
        /* Refused, the state unchanged, as --mode reference and --error
         * are on such a scene: the view would show the plain scene under
         * a heat map's name. */
        if (!sl_mode_is_geometry(m) && no_reference_because(lab))
            return redraw(no_reference_because(lab));
        set_mode(&lab->s, m);
        return redraw(NULL);
    }
    size_t count;
    const sl_key_info *k = sl_lab_keys(&count);
    for (size_t i = 0; i < count; i++)
        if (k[i].key == key)
            return k[i].run(lab, key);
    return unbound(lab, key);
}

/* In an exercise a key that changes a locked field is undone and says
 * which (exercise.h's guard), so the window never reaches a state that
 * --check refuses (docs/design.md, "Exercises and grading"). */
sl_action sl_lab_key(sl_lab *lab, int key)
{
    if (!sl_exercise_shown(lab))
        return lab_key(lab, key);
    sl_lab before = *lab;
    sl_action a = lab_key(lab, key);
    const char *refused = sl_exercise_guard(lab, &before);
    if (refused)
        a = redraw(refused);
    return a;
}
