/* scene_file.c - scene files in INI, parsed with libinih (see scene.h).
 *
 * inih does the splitting into sections and key = value pairs; everything
 * it would accept loosely is checked here first, line by line, in the
 * reader that feeds it (the reader knows the line number, which Debian's
 * inih does not pass to the handler): text only, line length, section
 * headers, "key = value" syntax.  Every value is checked where it is read,
 * so each message names the file, the line, the key and what is allowed,
 * before any GL call is made.  Over 500 lines: one format's sections, keys,
 * checks and messages. */
#include "core/scene/scene.h"
#include "core/formats/ini_lines.h"
#include "core/math/parse.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/materials.h"
#include "core/formats/scene_file.h"
#include "os/path.h"


enum { SEC_NONE = -1, SEC_MODEL = SL_MAX_LIGHTS, SEC_MATERIAL, SEC_VIEW, SEC_BACK, SEC_COUNT };

/* Most keys a section has: one bit each in `seen`. */
#define SF_MAX_KEYS 64

typedef struct sf_parse {
    sl_ini_where at;      /* file, line, failure; section: SEC_*, or a light index */
    int section_line[SEC_COUNT];
    unsigned long long seen[SEC_COUNT]; /* keys already given, one bit per key */
    int key_line[SEC_COUNT][SF_MAX_KEYS];
    sl_scene *s;
    const sl_scene_section *extra; /* [view], read by its owner (state_file.c) */
} sf_parse;

/* A message at the line being read (ini_lines.h). */
#define sf_fail(p, ...) sl_ini_fail_at(&(p)->at, (p)->at.line, __VA_ARGS__)

static const char *section_name(int sec, char *buf, size_t size)
{
    if (sec == SEC_MODEL)
        return "[model]";
    if (sec == SEC_MATERIAL)
        return "[material]";
    if (sec == SEC_BACK)
        return "[back_material]";
    if (sec == SEC_VIEW)
        return "[view]";
    snprintf(buf, size, "[light%d]", sec);
    return buf;
}

/* Section header: "[name]" with nothing after it but a comment.  Works
 * on a copy: inih still has to read the line. */
static void sf_header(void *ctx, const char *text)
{
    sf_parse *p = ctx;
    char name[256], why[200];
    if (!sl_ini_header(text, name, sizeof name, why, sizeof why)) {
        sf_fail(p, "%s", why);
        return;
    }

    int sec = SEC_NONE;
    if (strcmp(name, "model") == 0) {
        sec = SEC_MODEL;
    } else if (strcmp(name, "material") == 0) {
        sec = SEC_MATERIAL;
    } else if (strcmp(name, "back_material") == 0) {
        /* The back faces' own material (GL_BACK), GL's default to start. */
        sec = SEC_BACK;
        p->s->back_own = true;
    } else if (p->extra && strcmp(name, p->extra->name) == 0) {
        sec = SEC_VIEW;
    } else if (strncmp(name, "light", 5) == 0 && name[5] >= '0' && name[5] <= '9') {
        char *end;
        errno = 0;
        long i = strtol(name + 5, &end, 10);
        if (*end) {
            sf_fail(p, "unknown section '[%.40s]': expected [model], [material], [back_material], "
                    "[light0] to [light%d] or [view]", name, SL_MAX_LIGHTS - 1);
            return;
        }
        if (errno == ERANGE || i >= SL_MAX_LIGHTS) {
            sf_fail(p, "light index '%.20s' in [%.40s] is past the limit: expected [light0] to [light%d] "
                    "(GL guarantees %d lights)", name + 5, name, SL_MAX_LIGHTS - 1, SL_MAX_LIGHTS);
            return;
        }
        sec = (int)i;
    }
    if (sec == SEC_NONE) {
        sf_fail(p, "unknown section '[%.40s]': expected [model], [material], [back_material], "
                "[light0] to [light%d] or [view]", name, SL_MAX_LIGHTS - 1);
        return;
    }
    char buf[16];
    if (p->section_line[sec]) {
        sf_fail(p, "section %s appears twice (first on line %d): expected each section once",
                section_name(sec, buf, sizeof buf), p->section_line[sec]);
        return;
    }
    p->section_line[sec] = p->at.line;
    p->at.section = sec;
    /* A light section that is present turns that light on, even empty. */
    if (sec < SL_MAX_LIGHTS)
        p->s->lights[sec].enabled = true;
}

/* ---- values ---- */

/* Reads exactly n finite numbers separated by blanks or commas. */
static bool sf_numbers(sf_parse *p, const char *key, const char *value, float *out, int n,
                       const char *what)
{
    char sec[16], why[200];
    if (sl_parse_numbers(value, out, n, what, why, sizeof why))
        return true;
    sf_fail(p, "%s key '%s' = '%.40s': %s", section_name(p->at.section, sec, sizeof sec), key,
            value, why);
    return false;
}

static bool sf_bool(sf_parse *p, const char *key, const char *value, bool *out)
{
    if (sl_parse_bool(value, out))
        return true;
    char sec[16];
    sf_fail(p, "%s key '%s' = '%.40s': expected true or false", section_name(p->at.section, sec, sizeof sec),
            key, value);
    return false;
}

static int sf_choice(sf_parse *p, const char *key, const char *value, const char *const *names,
                     int count)
{
    for (int i = 0; i < count; i++)
        if (strcmp(value, names[i]) == 0)
            return i;
    char list[160];
    size_t n = 0;
    list[0] = '\0';
    for (int i = 0; i < count; i++)
        sl_list_add(list, sizeof list, &n, names[i]);
    char sec[16];
    sf_fail(p, "%s key '%s' = '%.40s': expected one of %s", section_name(p->at.section, sec, sizeof sec),
            key, value, list);
    return -1;
}

static bool sf_range(sf_parse *p, const char *key, const char *value, float *out, float lo, float hi,
                     const char *what)
{
    if (!sf_numbers(p, key, value, out, 1, what))
        return false;
    if (*out < lo || *out > hi) {
        char sec[16];
        sf_fail(p, "%s key '%s' = %.40s: expected %g to %g", section_name(p->at.section, sec, sizeof sec),
                key, value, (double)lo, (double)hi);
        return false;
    }
    return true;
}

/* ---- sections ---- */

static const char *const model_keys[] = {"ambient", "local_viewer", "two_side", "color_material",
                                         "color", "lighting", "object", "scale", "normalize",
                                         "shade", "clip"};
static const char *const material_keys[] = {"preset", "ambient", "diffuse", "specular", "emission",
                                            "shininess"};
static const char *const light_keys[] = {"position", "ambient", "diffuse", "specular",
                                         "spot_direction", "spot_cutoff", "spot_exponent",
                                         "attenuation", "light_frame", "enabled"};
#define NKEYS(a) ((int)(sizeof a / sizeof a[0]))

static void sf_model(sf_parse *p, int k, const char *key, const char *v)
{
    sl_scene *s = p->s;
    static const char *const cm[] = {"off", "ambient", "diffuse", "ambient_and_diffuse", "specular",
                                     "emission"};
    static const char *const objects[] = {"sphere", "fan"};
    static const char *const norm[] = {"off", "normalize", "rescale"};
    static const char *const shades[] = {"mode", "flat", "smooth"};
    int c;
    switch (k) {
    case 0: sf_numbers(p, key, v, s->model_ambient, 4, "r g b a"); break;
    case 1: sf_bool(p, key, v, &s->local_viewer); break;
    case 2: sf_bool(p, key, v, &s->two_side); break;
    case 3:
        if ((c = sf_choice(p, key, v, cm, 6)) >= 0)
            s->color_material = (sl_color_material)c;
        break;
    case 4: sf_numbers(p, key, v, s->color, 4, "r g b a"); break;
    case 5: sf_bool(p, key, v, &s->lighting); break;
    case 6:
        if ((c = sf_choice(p, key, v, objects, 2)) >= 0)
            s->object = (sl_object)c;
        break;
    case 7:
        if (sf_numbers(p, key, v, s->scale, 3, "x y z") &&
            (s->scale[0] == 0.0f || s->scale[1] == 0.0f || s->scale[2] == 0.0f))
            sf_fail(p, "[model] key 'scale' = '%.40s': a zero factor flattens the model: expected "
                    "3 non-zero numbers", v);
        break;
    case 8:
        if ((c = sf_choice(p, key, v, norm, 3)) >= 0)
            s->normalize = (sl_normalize_mode)c;
        break;
    case 9:
        if ((c = sf_choice(p, key, v, shades, 3)) >= 0)
            s->shade = (sl_shade)c;
        break;
    default: sf_bool(p, key, v, &s->clip); break;
    }
}

/* [material], or [back_material] with the same keys. */
static void sf_material(sf_parse *p, int k, const char *key, const char *v)
{
    const bool back = p->at.section == SEC_BACK;
    const char *sec = back ? "[back_material]" : "[material]";
    sl_material *m = back ? &p->s->back : &p->s->material;
    switch (k) {
    case 0: {
        if (p->seen[p->at.section] & ~1u) {
            sf_fail(p, "%s key 'preset' comes after other keys: expected it first, so "
                    "that the keys after it change the preset", sec);
            return;
        }
        int i = sl_material_find(v);
        if (i < 0) {
            char names[1024];
            sf_fail(p, "%s key 'preset' = '%.40s' is unknown: expected one of %s", sec, v,
                    sl_material_list(names, sizeof names));
            return;
        }
        *m = sl_material_at(i)->material;
        break;
    }
    case 1: sf_numbers(p, key, v, m->ambient, 4, "r g b a"); break;
    case 2: sf_numbers(p, key, v, m->diffuse, 4, "r g b a"); break;
    case 3: sf_numbers(p, key, v, m->specular, 4, "r g b a"); break;
    case 4: sf_numbers(p, key, v, m->emission, 4, "r g b a"); break;
    default: sf_range(p, key, v, &m->shininess, 0.0f, 128.0f, "the specular exponent"); break;
    }
}

static void sf_light(sf_parse *p, int k, const char *key, const char *v)
{
    sl_light *l = &p->s->lights[p->at.section];
    char sec[16];
    const char *sname = section_name(p->at.section, sec, sizeof sec);
    if (strcmp(key, "enabled") == 0) {
        /* A saved state keeps a light that is off but holds values of its
         * own (a preset's): its section is there, the light stays off. */
        sf_bool(p, key, v, &l->enabled);
        return;
    }
    switch (k) {
    case 0: sf_numbers(p, key, v, l->position, 4, "x y z w; w = 0 directional, 1 positional"); break;
    case 1: sf_numbers(p, key, v, l->ambient, 4, "r g b a"); break;
    case 2: sf_numbers(p, key, v, l->diffuse, 4, "r g b a"); break;
    case 3: sf_numbers(p, key, v, l->specular, 4, "r g b a"); break;
    case 4:
        if (sf_numbers(p, key, v, l->spot_direction, 3, "x y z") && l->spot_direction[0] == 0.0f &&
            l->spot_direction[1] == 0.0f && l->spot_direction[2] == 0.0f)
            sf_fail(p, "%s key 'spot_direction' = '%.40s' is zero: expected a non-zero direction x y z",
                    sname, v);
        break;
    case 5:
        if (sf_numbers(p, key, v, &l->spot_cutoff, 1, "degrees") &&
            !((l->spot_cutoff >= 0.0f && l->spot_cutoff <= 90.0f) || l->spot_cutoff == 180.0f))
            sf_fail(p, "%s key 'spot_cutoff' = %.40s: expected 0 to 90, or 180 (no spotlight)", sname, v);
        break;
    case 6: sf_range(p, key, v, &l->spot_exponent, 0.0f, 128.0f, "the spot exponent"); break;
    case 8: {
        /* Where glLightfv(GL_POSITION) is called (camera.h). */
        static const char *const frames[] = {"world", "eye", "model"};
        int c = sf_choice(p, key, v, frames, 3);
        if (c >= 0)
            l->frame = (sl_light_frame)c;
        break;
    }
    default:
        if (!sf_numbers(p, key, v, l->attenuation, 3, "constant linear quadratic"))
            break;
        for (int i = 0; i < 3; i++) {
            if (l->attenuation[i] < 0.0f) {
                sf_fail(p, "%s key 'attenuation' = '%.40s': factor %d is negative: expected "
                        "constant linear quadratic, each >= 0", sname, v, i + 1);
                return;
            }
        }
        if (l->attenuation[0] == 0.0f && l->attenuation[1] == 0.0f && l->attenuation[2] == 0.0f)
            sf_fail(p, "%s key 'attenuation' = '%.40s': all three factors are 0 (1/0 is infinite): "
                    "expected at least one > 0", sname, v);
        break;
    }
}

/* The section another module owns ([view]: state_file.c's table). */
static int sf_extra(sf_parse *p, const char *name, const char *value)
{
    const sl_scene_section *x = p->extra;
    int k = 0, n = x->key_count();
    while (k < n && strcmp(name, x->key_name(k)) != 0)
        k++;
    if (k == n) {
        char list[400];
        size_t len = 0;
        list[0] = '\0';
        for (int i = 0; i < n; i++)
            sl_list_add(list, sizeof list, &len, x->key_name(i));
        sf_fail(p, "[%s] has no key '%.40s': expected one of %s", x->name, name, list);
        return 0;
    }
    if (p->seen[SEC_VIEW] & (1ull << k)) {
        sf_fail(p, "[%s] key '%s' is given twice (first on line %d): expected each key once",
                x->name, name, p->key_line[SEC_VIEW][k]);
        return 0;
    }
    p->seen[SEC_VIEW] |= 1ull << k;
    p->key_line[SEC_VIEW][k] = p->at.line;
    char why[300];
    if (!x->read(k, value, x->ctx, why, sizeof why))
        sf_fail(p, "[%s] key '%s' = '%.40s': %s", x->name, name, value, why);
    return p->at.failed ? 0 : 1;
}

static int sf_handler(void *user, const char *section, const char *name, const char *value)
{
    (void)section; /* the reader tracked it, with its line */
    sf_parse *p = user;
    if (p->at.failed)
        return 0;
    if (p->at.section == SEC_VIEW)
        return sf_extra(p, name, value);
    const char *const *keys = light_keys;
    int nkeys = NKEYS(light_keys);
    if (p->at.section == SEC_MODEL) {
        keys = model_keys;
        nkeys = NKEYS(model_keys);
    } else if (p->at.section == SEC_MATERIAL || p->at.section == SEC_BACK) {
        keys = material_keys;
        nkeys = NKEYS(material_keys);
    }
    int k = 0;
    while (k < nkeys && strcmp(name, keys[k]) != 0)
        k++;
    char sec[16];
    const char *sname = section_name(p->at.section, sec, sizeof sec);
    if (k == nkeys) {
        char list[200];
        size_t n = 0;
        list[0] = '\0';
        for (int i = 0; i < nkeys; i++)
            sl_list_add(list, sizeof list, &n, keys[i]);
        sf_fail(p, "%s has no key '%.40s': expected one of %s", sname, name, list);
        return 0;
    }
    if (p->seen[p->at.section] & (1ull << k)) {
        sf_fail(p, "%s key '%s' is given twice (first on line %d): expected each key once", sname,
                name, p->key_line[p->at.section][k]);
        return 0;
    }
    p->seen[p->at.section] |= 1ull << k;
    p->key_line[p->at.section][k] = p->at.line;
    if (p->at.section == SEC_MODEL)
        sf_model(p, k, name, value);
    else if (p->at.section == SEC_MATERIAL || p->at.section == SEC_BACK)
        sf_material(p, k, name, value);
    else
        sf_light(p, k, name, value);
    return p->at.failed ? 0 : 1;
}

bool sl_scene_file_parse(const char *file, const char *text, size_t len,
                         const sl_scene_section *extra, sl_scene *out, char *err, size_t errlen)
{
    sf_parse p;
    memset(&p, 0, sizeof p);
    p.at = (sl_ini_where){.file = file, .section = SEC_NONE, .err = err, .errlen = errlen};
    sl_scene scene;
    sl_scene_gl_defaults(&scene);
    p.s = &scene;
    p.extra = extra;
    if (extra && extra->key_count() > SF_MAX_KEYS) {
        if (err && errlen)
            snprintf(err, errlen, "%s: [%s] has %d keys: a scene file's section holds at most %d",
                     file, extra->name, extra->key_count(), SF_MAX_KEYS);
        return false;
    }

    /* Text only: a NUL or a control byte means a binary file (or the
     * wrong file), which inih would read as garbage keys. */
    const sl_ini_loop loop = {
        .text = text, .len = len, .at = &p.at, .no_section = SEC_NONE, .ctx = &p,
        .what = "an INI scene file of [sections] and key = value lines",
        .sections = "[model], [material], [lightN] or [view]",
        .header = sf_header, .handler = sf_handler,
    };
    if (!sl_ini_run(&loop))
        return false;
    /* A file with no section at all (empty, or comments only) is a
     * mistake - a cut-off copy, a wrong redirect - not a request for GL's
     * defaults, which would draw an unlit-looking sphere without a word
     * (an empty scene file is bad input: exit 2). */
    bool any_section = false;
    for (int i = 0; i < SEC_COUNT; i++)
        any_section = any_section || p.section_line[i] != 0;
    if (!any_section) {
        if (err && errlen)
            snprintf(err, errlen, "%s: no section: expected [model], [material] or [light0] to "
                     "[light%d] (the file is empty or holds only comments)", file, SL_MAX_LIGHTS - 1);
        return false;
    }
    /* The scene's name: the file's base name without ".ini". */
    const char *base = sl_path_last_sep(file);
    base = base ? base + 1 : file;
    size_t bl = strlen(base);
    if (bl > 4 && strcmp(base + bl - 4, ".ini") == 0)
        bl -= 4;
    snprintf(scene.name, sizeof scene.name, "%.*s", (int)(bl < SL_SCENE_NAME_MAX - 1 ? bl : SL_SCENE_NAME_MAX - 1), base);

    char why[256];
    if (!sl_scene_validate(&scene, why, sizeof why)) {
        if (err && errlen)
            snprintf(err, errlen, "%s: %s", file, why);
        return false;
    }
    *out = scene;
    return true;
}

