/* lab_lessons.c - the keys for the lecture's switches and the camera (see lab_lessons.h). */
#include "core/lab/keys/lab_lessons.h"

#include <math.h>
#include <string.h>

#include "core/math/vec.h"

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

static const char *const selected[SL_MAX_LIGHTS] = {
    "light 0 selected (j): J, y u b k w change it", "light 1 selected (j): J, y u b k w change it",
    "light 2 selected (j): J, y u b k w change it", "light 3 selected (j): J, y u b k w change it",
    "light 4 selected (j): J, y u b k w change it", "light 5 selected (j): J, y u b k w change it",
    "light 6 selected (j): J, y u b k w change it", "light 7 selected (j): J, y u b k w change it",
};

sl_action sl_key_select_light(sl_lab *lab, int key)
{
    (void)key;
    lab->s.light_sel = (lab->s.light_sel + 1) % SL_MAX_LIGHTS;
    return redraw(selected[lab->s.light_sel]);
}

static sl_light *sel(sl_lab *lab)
{
    int i = lab->s.light_sel;
    return &lab->s.scene.lights[i >= 0 && i < SL_MAX_LIGHTS ? i : 0];
}

sl_action sl_key_toggle_light(sl_lab *lab, int key)
{
    (void)key;
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    l->enabled = !l->enabled;
    if (!lab->s.scene.lighting)
        return redraw("lighting is off (i): no light shows until it is on");
    if (!l->enabled)
        return redraw("glDisable(GL_LIGHTi): the light is off (slide 17)");
    /* A light GL starts with (lights 1-7 black) adds nothing. */
    const float *d = l->diffuse, *a = l->ambient, *s = l->specular;
    if (d[0] + d[1] + d[2] + a[0] + a[1] + a[2] + s[0] + s[1] + s[2] == 0.0f)
        return redraw("glEnable(GL_LIGHTi): on, but its colours are GL's black: d raises light 0's");
    return redraw("glEnable(GL_LIGHTi): the light is on (slide 17)");
}

sl_action sl_key_spot_cutoff(sl_lab *lab, int key)
{
    if (is_fan(lab))
        return redraw(FAN_UNLIT);
    sl_light *l = sel(lab);
    float c = l->spot_cutoff;
    /* GL takes [0, 90] or 180 (no cone): past 90 the next step is 180. */
    if (key == 'y')
        c = c >= 90.0f ? 180.0f : fminf(c + SL_LAB_CUTOFF_STEP, 90.0f);
    else
        c = c > 90.0f ? 90.0f : fmaxf(c - SL_LAB_CUTOFF_STEP, 0.0f);
    if (c == l->spot_cutoff)
        return redraw(key == 'y' ? "cutoff 180: no cone, a point light (slide 13)"
                                 : "cutoff 0 is GL's smallest cone: nothing lit");
    l->spot_cutoff = c;
    if (!l->enabled)
        return redraw("the selected light is off: J switches it on");
    if (c == 180.0f)
        return redraw("GL_SPOT_CUTOFF 180: no cone, the spotlight is a point source (slide 13)");
    return redraw("GL_SPOT_CUTOFF: light outside the cone is cut off (slides 13, 24)");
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
        return redraw(key == 'u' ? "GL_SPOT_EXPONENT is at GL's maximum, 128"
                                 : "GL_SPOT_EXPONENT is at GL's minimum, 0");
    l->spot_exponent = e;
    if (l->spot_cutoff == 180.0f)
        return redraw("no cone (cutoff 180): the exponent acts inside a cone; y narrows it");
    return redraw("GL_SPOT_EXPONENT: cos^e of the angle off the axis, brighter in the centre "
                  "(slide 14)");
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
    if (l->spot_cutoff == 180.0f)
        return redraw("no cone (cutoff 180): the direction matters inside a cone; y narrows it");
    return redraw("GL_SPOT_DIRECTION turned about y (slide 24)");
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
        return redraw("attenuation changed, but the light is directional (w = 0): GL "
                      "attenuates positional lights only; w makes it a point");
    return redraw(attenuations[next].message);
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
        return redraw("w = 0: a directional light, parallel rays from (x, y, z) (slides 22-23)");
    }
    p[3] = 1.0f;
    return redraw("w = 1: a point light at (x, y, z), rays spread from it (slides 22-23)");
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
        return redraw("GL_LIGHT_MODEL_TWO_SIDE: back faces use the reversed normal, the inside "
                      "is lit");
    }
    s->clip = false;
    s->two_side = false;
    return redraw("the closed sphere: one-sided lighting");
}
