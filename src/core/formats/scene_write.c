/* scene_write.c - a scene as scene-file text (see scene_write.h). */
#include "core/formats/scene_write.h"

#include <string.h>

#include "core/math/decimal.h"

static void vec(sl_text_buf *b, const char *key, const float *v, int n)
{
    char f[SL_DECIMAL_MAX];
    sl_text_buf_printf(b, "%s =", key);
    for (int i = 0; i < n; i++)
        sl_text_buf_printf(b, " %s", sl_decimal_float(v[i], f));
    sl_text_buf_printf(b, "\n");
}

static void one(sl_text_buf *b, const char *key, float v)
{
    vec(b, key, &v, 1);
}

void sl_scene_write(sl_text_buf *b, const sl_scene *s)
{
    static const char *const cm[] = {"off", "ambient", "diffuse", "ambient_and_diffuse",
                                     "specular", "emission"};
    static const char *const objects[] = {"sphere", "fan"};
    static const char *const norm[] = {"off", "normalize", "rescale"};
    static const char *const shades[] = {"mode", "flat", "smooth"};
    /* Every key is written, GL's defaults too: the file says the whole
     * state, and a reader need not know GL's tables. */
    sl_text_buf_printf(b, "\n[model]\n");
    vec(b, "ambient", s->model_ambient, 4);
    sl_text_buf_printf(b, "local_viewer = %s\n", s->local_viewer ? "true" : "false");
    sl_text_buf_printf(b, "two_side = %s\n", s->two_side ? "true" : "false");
    sl_text_buf_printf(b, "color_material = %s\n", cm[s->color_material]);
    vec(b, "color", s->color, 4);
    sl_text_buf_printf(b, "lighting = %s\n", s->lighting ? "true" : "false");
    sl_text_buf_printf(b, "object = %s\n", objects[s->object]);
    vec(b, "scale", s->scale, 3);
    sl_text_buf_printf(b, "normalize = %s\n", norm[s->normalize]);
    sl_text_buf_printf(b, "shade = %s\n", shades[s->shade]);
    sl_text_buf_printf(b, "clip = %s\n", s->clip ? "true" : "false");

    /* The back's own material only when it has one: a file without
     * [back_material] lights both faces with [material]. */
    for (int face = 0; face < (s->back_own ? 2 : 1); face++) {
        const sl_material *m = face ? &s->back : &s->material;
        sl_text_buf_printf(b, "\n[%s]\n", face ? "back_material" : "material");
        vec(b, "ambient", m->ambient, 4);
        vec(b, "diffuse", m->diffuse, 4);
        vec(b, "specular", m->specular, 4);
        vec(b, "emission", m->emission, 4);
        one(b, "shininess", m->shininess);
    }

    for (int i = 0; i < SL_MAX_LIGHTS; i++) {
        const sl_light *l = &s->lights[i];
        sl_light gl;
        sl_light_gl_defaults(&gl, i);
        gl.enabled = l->enabled;
        /* A section turns its light on; a light that is off is written
         * only when it holds values of its own (a preset's, kept for when
         * it is turned on), marked so. */
        if (!l->enabled && memcmp(&gl, l, sizeof gl) == 0)
            continue;
        sl_text_buf_printf(b, "\n[light%d]\n", i);
        if (!l->enabled)
            sl_text_buf_printf(b, "enabled = false\n");
        vec(b, "position", l->position, 4);
        vec(b, "ambient", l->ambient, 4);
        vec(b, "diffuse", l->diffuse, 4);
        vec(b, "specular", l->specular, 4);
        vec(b, "spot_direction", l->spot_direction, 3);
        one(b, "spot_cutoff", l->spot_cutoff);
        one(b, "spot_exponent", l->spot_exponent);
        vec(b, "attenuation", l->attenuation, 3);
        sl_text_buf_printf(b, "light_frame = %s\n", sl_light_frame_name(l->frame));
    }
}

