/* lab_lessons.c - the keys for the lecture's switches and the camera (see lab_lessons.h). */
#include "core/lab/keys/lab_lessons.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "core/math/vec.h"
#include "core/scene/materials.h"
#include "os/printf.h"

static sl_action redraw(const char *message)
{
    sl_action a = {SL_ACT_REDRAW, message};
    return a;
}

static bool is_fan(const sl_lab *lab)
{
    return lab->s.scene.object == SL_OBJECT_FAN;
}
#define FAN_UNLIT "the fan is drawn unlit (slides 33-38): lights change nothing"

sl_action sl_key_projection(sl_lab *lab, int key)
{
    (void)key;
    sl_camera *c = &lab->s.camera;
    c->projection = c->projection == SL_PROJ_ORTHO ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
    /* The same +-1.5 in the plane through the centre (camera.h): the
     * outline grows a little, the near side is seen larger. */
    return redraw(c->projection == SL_PROJ_PERSPECTIVE
                      ? "perspective: glFrustum, the eye 6 units away (fovy 28.07)"
                      : "orthographic: glOrtho, the lecture's view");
}

sl_action sl_key_orbit(sl_lab *lab, int key)
{
    sl_camera *c = &lab->s.camera;
    switch (key) {
    case '[': c->yaw = sl_wrap_degrees(c->yaw - SL_LAB_ORBIT_STEP); break;
    case ']': c->yaw = sl_wrap_degrees(c->yaw + SL_LAB_ORBIT_STEP); break;
    case '{': c->pitch = sl_wrap_degrees(c->pitch - SL_LAB_ORBIT_STEP); break;
    default: c->pitch = sl_wrap_degrees(c->pitch + SL_LAB_ORBIT_STEP); break;
    }
    if (sl_camera_at_home(c))
        return redraw("the camera is home at (0,0,6)");
    /* Lights in the world frame stay in the scene; eye lights follow. */
    return redraw(key == '[' || key == ']'
                      ? "the camera orbits about y: world lights stay, eye lights come along"
                      : "the camera orbits about x: world lights stay, eye lights come along");
}

sl_action sl_key_light_frame(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_scene *s = &lab->s.scene;
    /* All lights together: the lesson is where glLightfv(GL_POSITION)
     * stands, and one frame for every light keeps the picture readable. */
    static const sl_light_frame next[] = {[SL_LIGHT_FRAME_WORLD] = SL_LIGHT_FRAME_EYE,
                                          [SL_LIGHT_FRAME_EYE] = SL_LIGHT_FRAME_MODEL,
                                          [SL_LIGHT_FRAME_MODEL] = SL_LIGHT_FRAME_WORLD};
    sl_light_frame f = next[s->lights[0].frame];
    bool positional = false;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        s->lights[i].frame = f;
        positional = positional || (s->lights[i].enabled && s->lights[i].position[3] != 0.0f);
    }
    const bool home = sl_camera_at_home(&lab->s.camera);
    const bool turned = lab->s.rot_x != 0.0f || lab->s.rot_y != 0.0f;
    switch (f) {
    case SL_LIGHT_FRAME_EYE:
        /* Before glTranslatef(0,0,-6): a positional light's numbers are
         * relative to the eye, a direction is the same as in the world
         * frame while the camera is at home, so the picture may not move:
         * say what will show it. */
        if (home && !positional)
            return redraw("lights in the eye frame: a direction looks the same at home; orbit "
                          "with [ ] to see the light go with the viewer");
        return redraw("lights in the eye frame: set before the camera, they move with the viewer");
    case SL_LIGHT_FRAME_MODEL:
        /* At rotation 0,0 the model's matrix adds nothing. */
        if (!turned)
            return redraw("lights in the model frame: the same picture at rotation 0,0; turn "
                          "with the arrows and the light turns along");
        return redraw("lights in the model frame: set after glRotatef, they turn with it");
    default:
        return redraw("lights in the world frame: set after the camera, fixed in the scene");
    }
}

sl_action sl_key_lighting(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_scene *s = &lab->s.scene;
    s->lighting = !s->lighting;
    return redraw(s->lighting ? "GL_LIGHTING on: Phong lighting decides each vertex's colour"
                              : "GL_LIGHTING off: glColor alone; normals, lights and material "
                                "are ignored (slide 18)");
}

/* --- the selected light's keys: each message names the light -------- */

static int sel_index(const sl_lab *lab)
{
    int i = lab->s.light_sel;
    return i >= 0 && i < SL_MAX_LIGHTS ? i : 0;
}

static sl_light *sel(sl_lab *lab)
{
    return &lab->s.scene.lights[sel_index(lab)];
}

/* Every message starts "light 2 (point): ", which light a key changed and
 * what kind it is, so a key that changes a light nobody sees says so (j j
 * J y in --scene point changed black light 2, and the message named no
 * light). */
SL_PRINTF(2, 3)
static sl_action said(sl_lab *lab, const char *fmt, ...)
{
    int i = sel_index(lab);
    int n = snprintf(lab->said, sizeof lab->said, "light %d (%s): ", i, sl_light_kind(sel(lab)));
    va_list ap;
    va_start(ap, fmt);
    if (n > 0 && (size_t)n < sizeof lab->said)
        vsnprintf(lab->said + n, sizeof lab->said - (size_t)n, fmt, ap);
    va_end(ap);
    return redraw(lab->said);
}

/* Why a change to the selected light cannot show, or NULL. */
static const char *unseen(const sl_lab *lab, const sl_light *l)
{
    if (!lab->s.scene.lighting)
        return "changed, but lighting is off (i): no light shows until it is on";
    if (!l->enabled)
        return "changed, but it is off: J switches it on";
    if (sl_light_is_black(l))
        return "changed, but its colours are GL's black: g shows its numbers, Tab and Up "
               "raise them";
    return NULL;
}

sl_action sl_key_select_light(sl_lab *lab, int key)
{
    (void)key;
    lab->s.light_sel = (lab->s.light_sel + 1) % SL_MAX_LIGHTS;
    const sl_light *l = sel(lab);
    return said(lab, "selected (j), %s%s: J y u b k w change it", l->enabled ? "on" : "off",
                l->enabled && sl_light_is_black(l) ? ", GL's black" : "");
}

sl_action sl_key_toggle_light(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    int i = sel_index(lab);
    l->enabled = !l->enabled;
    if (!lab->s.scene.lighting)
        return said(lab, "%s, but lighting is off (i): no light shows until it is on",
                    l->enabled ? "on" : "off");
    if (!l->enabled)
        return said(lab, "glDisable(GL_LIGHT%d): the light is off (slide 17)", i);
    /* A light GL starts with (lights 1-7 black) adds nothing. */
    if (sl_light_is_black(l))
        return said(lab, "glEnable(GL_LIGHT%d): on, but its colours are GL's black: g shows "
                         "its numbers, Tab and Up raise them",
                    i);
    return said(lab, "glEnable(GL_LIGHT%d): the light is on (slide 17)", i);
}

sl_action sl_key_spot_cutoff(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    const bool directional = l->position[3] == 0.0f;
    float c = l->spot_cutoff;
    /* GL takes [0, 90] or 180 (no cone): past 90 the next step is 180. */
    if (key == 'y')
        c = c >= 90.0f ? 180.0f : fminf(c + SL_LAB_CUTOFF_STEP, 90.0f);
    else
        c = c > 90.0f ? 90.0f : fmaxf(c - SL_LAB_CUTOFF_STEP, 0.0f);
    if (c == l->spot_cutoff) {
        if (key != 'y')
            return said(lab, "cutoff 0 is GL's smallest cone: nothing lit");
        return directional ? said(lab, "cutoff 180 already: no cone, parallel rays")
                           : said(lab, "cutoff 180 already: no cone, a point light (slide 13)");
    }
    l->spot_cutoff = c;
    const char *why = unseen(lab, l);
    if (why)
        return said(lab, "cutoff %g %s", (double)c, why);
    if (c == 180.0f)
        return directional
                   ? said(lab, "GL_SPOT_CUTOFF 180: no cone, parallel rays as before (slide 22)")
                   : said(lab, "GL_SPOT_CUTOFF 180: no cone, the spotlight is a point source "
                               "(slide 13)");
    /* Spec 2.14.1: w = 0 makes the light's vector the same at every
     * vertex, so the cone holds all of the sphere or none of it. */
    if (directional)
        return said(lab, "GL_SPOT_CUTOFF %g: one direction for every vertex, so the whole "
                         "sphere is inside the cone or not; w makes it a point",
                    (double)c);
    return said(lab, "GL_SPOT_CUTOFF %g: light outside the cone is cut off (slides 13, 24)",
                (double)c);
}

sl_action sl_key_spot_exponent(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    float e = fminf(fmaxf(l->spot_exponent + (key == 'u' ? SL_LAB_EXPONENT_STEP
                                                         : -SL_LAB_EXPONENT_STEP),
                          0.0f),
                    128.0f);
    if (e == l->spot_exponent)
        return key == 'u' ? said(lab, "GL_SPOT_EXPONENT is at GL's maximum, 128")
                          : said(lab, "GL_SPOT_EXPONENT is at GL's minimum, 0");
    l->spot_exponent = e;
    const char *why = unseen(lab, l);
    if (why)
        return said(lab, "exponent %g %s", (double)e, why);
    if (l->spot_cutoff == 180.0f)
        return said(lab, "exponent %g, but no cone (cutoff 180): the exponent acts inside a "
                         "cone; Y narrows it",
                    (double)e);
    if (l->position[3] == 0.0f)
        return said(lab, "GL_SPOT_EXPONENT %g: directional, one angle for every vertex, so "
                         "the whole sphere dims or brightens",
                    (double)e);
    return said(lab, "GL_SPOT_EXPONENT %g: cos^e of the angle off the axis, brighter in the "
                     "centre (slide 14)",
                (double)e);
}

sl_action sl_key_spot_turn(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    double a = (key == 'b' ? 1.0 : -1.0) * SL_LAB_SPOT_TURN_STEP * 3.14159265358979323846 / 180.0;
    double x = l->spot_direction[0], z = l->spot_direction[2];
    /* About y, keeping the direction's length: it never becomes zero. */
    double nx = x * cos(a) + z * sin(a), nz = -x * sin(a) + z * cos(a);
    l->spot_direction[0] = (float)nx;
    l->spot_direction[2] = (float)nz;
    if (fabsf(l->spot_direction[0]) < 1e-6f)
        l->spot_direction[0] = 0.0f;
    if (fabsf(l->spot_direction[2]) < 1e-6f)
        l->spot_direction[2] = 0.0f;
    const char *why = unseen(lab, l);
    if (why)
        return said(lab, "spot direction %s", why);
    if (l->spot_cutoff == 180.0f)
        return said(lab, "spot direction turned, but no cone (cutoff 180): the direction "
                         "matters inside a cone; Y narrows it");
    return said(lab, "GL_SPOT_DIRECTION turned about y (slide 24)");
}

/* Slides 8-9's 1/(a + b q + c q^2), a few settings a student can compare. */
static const struct {
    float abc[3];
    const char *message;
} attenuations[] = {
    {{1.0f, 0.0f, 0.0f}, "attenuation 1 0 0: none, GL's default"},
    {{1.0f, 0.5f, 0.0f}, "attenuation 1 0.5 0: linear in the distance q"},
    {{1.0f, 0.0f, 0.25f}, "attenuation 1 0 0.25: quadratic, as slide 8's 1/q^2"},
    {{1.0f, 0.5f, 0.25f}, "attenuation 1 0.5 0.25: all three terms (slide 9)"},
    {{0.5f, 0.0f, 0.0f}, "attenuation 0.5 0 0: a constant below 1 brightens"},
};
#define ATTENUATIONS ((int)(sizeof attenuations / sizeof attenuations[0]))

sl_action sl_key_attenuation(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    int at = 0;
    for (int i = 0; i < ATTENUATIONS; i++)
        if (memcmp(l->attenuation, attenuations[i].abc, sizeof l->attenuation) == 0)
            at = i;
    int next = (at + 1) % ATTENUATIONS;
    memcpy(l->attenuation, attenuations[next].abc, sizeof l->attenuation);
    if (l->position[3] == 0.0f)
        return said(lab, "attenuation changed, but the light is directional (w = 0): GL "
                         "attenuates positional lights only; w makes it a point");
    const char *why = unseen(lab, l);
    if (why)
        return said(lab, "attenuation %s", why);
    return said(lab, "%s", attenuations[next].message);
}

sl_action sl_key_w(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    float *p = l->position;
    if (p[3] != 0.0f) {
        /* Keep the direction the point was in: (x, y, z, w) -> (x/w, y/w, z/w, 0). */
        for (int i = 0; i < 3; i++)
            p[i] /= p[3];
        p[3] = 0.0f;
        if (p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f)
            p[2] = 1.0f; /* a point at the origin has no direction: towards the viewer */
        const char *why = unseen(lab, l);
        return why ? said(lab, "w = 0 %s", why)
                   : said(lab, "w = 0: parallel rays from (x, y, z) (slides 22-23)");
    }
    p[3] = 1.0f;
    const char *why = unseen(lab, l);
    return why ? said(lab, "w = 1 %s", why)
               : said(lab, "w = 1: rays spread from (x, y, z) (slides 22-23)");
}

sl_action sl_key_emission(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    float *e = lab->s.scene.material.emission;
    bool on = e[0] != 0.0f || e[1] != 0.0f || e[2] != 0.0f;
    static const float glow[3] = {0.3f, 0.15f, 0.0f};
    for (int i = 0; i < 3; i++)
        e[i] = on ? 0.0f : glow[i];
    return redraw(on ? "GL_EMISSION 0: the material gives no light of its own"
                     : "GL_EMISSION 0.3 0.15 0: added everywhere, lit or not");
}

static void turn_y(float *v, double degrees)
{
    double a = degrees * 3.14159265358979323846 / 180.0, c = cos(a), s = sin(a);
    double x = v[0], z = v[2];
    /* As glRotatef(degrees, 0, 1, 0) turns a vector. */
    v[0] = (float)(c * x + s * z);
    v[2] = (float)(-s * x + c * z);
}

void sl_lab_turn_light(sl_lab *lab, double degrees)
{
    if (!isfinite(degrees))
        return;
    sl_light *l = &lab->s.scene.lights[0];
    double d = fmod(degrees, 360.0);
    turn_y(l->position, d);
    turn_y(l->spot_direction, d);
}

sl_action sl_key_light_orbit(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    lab->ov.light_orbit = !lab->ov.light_orbit;
    if (!lab->ov.light_orbit)
        return redraw("light 0 stops where it is");
    if (!lab->s.scene.lights[0].enabled)
        return redraw("light 0 circles, but it is off: J (with light 0 selected) turns it on");
    return redraw("light 0 circles the sphere: at depth 0-1 Gouraud's highlight jumps from "
                  "vertex to vertex, subdivided it glides");
}

/* The material the back faces get from K: a contrast to most fronts. */
#define BACK_PRESET "turquoise"

sl_action sl_key_back_material(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_scene *s = &lab->s.scene;
    s->back_own = !s->back_own;
    if (!s->back_own)
        return redraw("GL_FRONT_AND_BACK: the back faces have the front's material again");
    int i = sl_material_find(BACK_PRESET);
    if (i >= 0)
        s->back = sl_material_at(i)->material;
    if (!s->clip || !s->two_side)
        return redraw("glMaterialfv(GL_BACK, ...): " BACK_PRESET " inside; it shows only with the "
                      "sphere cut open and two-sided lighting (W, W)");
    return redraw("glMaterialfv(GL_BACK, ...): the inside is " BACK_PRESET ", lit with the "
                  "reversed normal; the outside keeps GL_FRONT's material");
}

/* True when light 0 is on and it and every other light on shine along
 * the view axis, (0, 0, z), in the world or eye frame at home. */
static bool lit_only_on_axis(const sl_scene *s)
{
    if (!s->lights[0].enabled)
        return false;
    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        if (l->enabled && (l->position[0] != 0.0f || l->position[1] != 0.0f))
            return false;
    }
    return true;
}

/* Slides 22-23's light direction, where the cut sphere's inside shows. */
static const float OFF_AXIS[4] = {-1.0f, 1.0f, 1.0f, 0.0f};

sl_action sl_key_cut_open(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_scene *s = &lab->s.scene;
    /* closed -> cut open, one-sided -> cut open, two-sided -> closed */
    if (!s->clip) {
        s->clip = true;
        s->two_side = false;
        return redraw("cut open by glClipPlane: the inside is dark, back faces are lit as if "
                      "facing away");
    }
    if (!s->two_side) {
        s->two_side = true;
        /* Lit from the viewer's axis (the lecture's (0,0,1,0)), the
         * reversed inner normals face the light as the outer ones do: the
         * cut sphere reads as a solid egg.  Light 0 moves up and left
         * (slides 22-23's direction), where the inside shows. */
        if (lit_only_on_axis(s)) {
            memcpy(s->lights[0].position, OFF_AXIS, sizeof OFF_AXIS);
            return redraw("GL_LIGHT_MODEL_TWO_SIDE: the inside is lit by the reversed normal; "
                          "light 0 moved to (-1, 1, 1, 0): from the viewer it lit the inside "
                          "as the outside, a solid egg");
        }
        return redraw("GL_LIGHT_MODEL_TWO_SIDE: back faces use the reversed normal, the inside "
                      "is lit");
    }
    s->clip = false;
    s->two_side = false;
    if (memcmp(s->lights[0].position, OFF_AXIS, sizeof OFF_AXIS) == 0)
        return redraw("the closed sphere: one-sided lighting; light 0 stays at (-1, 1, 1, 0), "
                      "r restores the scene's");
    return redraw("the closed sphere: one-sided lighting");
}
