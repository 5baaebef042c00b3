/* tour_file.c - tour files, read with libinih (see tour.h): the reader's
 * side of the tour module, as scene_file.c is the scene module's.  It sits
 * above the key handler (it replays each step's keys with sl_lab_key),
 * while tour.c, which the key table's PgDn / PgUp rows call, sits below
 * it.  A step's picture keys are the field table's (fields.h).
 *
 * The reading follows scene_file.c: inih splits the text into sections and
 * key = value pairs, and the reader that feeds it line by line checks first
 * what inih would take loosely (text only, line length, headers, "key =
 * value"), because Debian's inih does not give its handler the line number.
 * A step is checked as a whole when its section ends: its keys are replayed
 * on a lab of its own, so the state PgDn shows is computed once, here.
 * Over 500 lines: one format's keys, checks and messages. */
#include "core/lab/tour.h"
#include "core/formats/ini_lines.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/state/compare_cells.h"
#include "core/lab/lab.h"
#include "core/light/reference.h"
#include "core/formats/state_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/keys.h"
#include "core/math/parse.h"
#include "core/state/fields.h"
#include "os/path.h"

/* A tour is a few pages of text; a megabyte is a mistake. */
#define TOUR_MAX_BYTES (1u << 20)
/* Keys one step may replay: a lesson needs a handful. */
#define TOUR_MAX_KEYS 256
#define TOUR_MAX_SLIDE 999
#define TOUR_MAX_LESSON 999

enum { SEC_NONE, SEC_TOUR, SEC_STEP };
/* A step's own keys; the picture's fields with a tour key (fields.h) are
 * keys K_FIELD + their row. */
enum { K_SLIDES, K_CAPTION, K_LESSON, K_SCENE, K_KEYS, K_FIELD, K_MAX = K_FIELD + 64 };
static const char *const step_keys[K_FIELD] = {"slides", "caption", "lesson", "scene", "keys"};

/* The step being read: what its keys said, before they are replayed. */
typedef struct step_draft {
    sl_tour_step st;
    sl_scene scene;
    sl_state s;     /* the fields the step gives, over the lab's defaults */
    sl_overlays ov; /* compare: the step's compare view (sl_tour_step) */
    int keys[TOUR_MAX_KEYS];
    int nkeys;
} step_draft;

typedef struct tour_parse {
    sl_ini_where at;           /* file, line, section, failure */
    char dir[4096];            /* where a relative scene path is looked for */
    int tour_line;             /* of [tour], 0 while none */
    bool title_seen;
    int title_line;
    unsigned long long seen;   /* keys of the current step given, one bit each */
    int key_line[K_MAX];
    sl_tour *t;
    step_draft d;
} tour_parse;

/* A message at a line (ini_lines.h), or at the line being read. */
#define FAIL_AT(p, line, ...) sl_ini_fail_at(&(p)->at, (line), __VA_ARGS__)
#define FAIL(p, ...) FAIL_AT((p), (p)->at.line, __VA_ARGS__)

/* ---- a step: defaults, then checked and replayed when its section ends ---- */

/* The loop's begin (sl_ini_titled), so it takes the parse as void *. */
static void draft_begin(void *ctx)
{
    tour_parse *p = ctx;
    step_draft *d = &p->d;
    memset(&d->st, 0, sizeof d->st);
    d->st.line = p->at.line;
    sl_scene_preset("lecture", &d->scene);
    sl_lab lab;
    sl_lab_init(&lab);
    d->s = lab.s;
    d->ov = lab.ov;
    d->nkeys = 0;
    p->seen = 0;
    memset(p->key_line, 0, sizeof p->key_line);
}

/* Also the loop's end, so it takes the parse as void *. */
static void draft_end(void *ctx)
{
    tour_parse *p = ctx;
    if (p->at.failed || p->at.section != SEC_STEP)
        return;
    step_draft *d = &p->d;
    for (int k = 0; k < 2; k++) {
        if (!(p->seen & (1ull << k))) {
            FAIL_AT(p, d->st.line, "[step] lacks key '%s': expected every step to give its "
                    "slides and a caption", step_keys[k]);
            return;
        }
    }
    /* The step on a lab of its own: the defaults, the step's values, then
     * its keys, exactly as a viewer would press them from there. */
    sl_lab lab;
    sl_lab_init(&lab);
    sl_lab_set_scene(&lab, &d->scene);
    for (int k = 0; k < sl_field_count(); k++) {
        const sl_field *f = sl_field_at(k);
        if (f->tour && f->part == SL_FIELD_STATE)
            sl_field_copy(f, &d->s, &d->ov, &lab.s, &lab.ov);
    }
    d->st.compare = d->ov.compare;
    d->st.compare_set = d->ov.compare_set;
    d->st.plate = d->ov.plate; /* lesson 10's table of materials (plate.h) */
    lab.start = lab.s;
    for (int i = 0; i < d->nkeys; i++) {
        int key = d->keys[i];
        char what[96];
        if (key == SL_KEY_PAGE_DOWN || key == SL_KEY_PAGE_UP) {
            FAIL_AT(p, p->key_line[K_KEYS], "[step] key 'keys': '<%s>' moves the tour: expected "
                    "keys that change this step's picture",
                    key == SL_KEY_PAGE_DOWN ? "pgdn" : "pgup");
            return;
        }
        /* The window refuses a reference or error key on a scene without
         * a sphere (lab.c): the step would show the scene as it is. */
        sl_mode asked;
        if (sl_mode_for_key(key, &asked) && !sl_mode_is_geometry(asked) &&
            !sl_reference_supports(&lab.s.scene)) {
            char geo[SL_MODE_LIST_MAX];
            FAIL_AT(p, p->key_line[K_KEYS], "[step] key 'keys': mode %s needs the sphere: scene "
                    "'%.60s' has no per-pixel reference, and the window refuses key %c there: "
                    "expected %s, or a scene that shows the sphere",
                    sl_mode_name(asked), lab.s.scene.name, key,
                    sl_mode_geometry_list(geo, sizeof geo));
            return;
        }
        /* memcpy, not assignment: memcmp below compares the padding too. */
        sl_overlays before;
        memcpy(&before, &lab.ov, sizeof before);
        sl_action a = sl_lab_key(&lab, key);
        if ((a.flags & (SL_ACT_SAVE | SL_ACT_QUIT)) ||
            memcmp(&before, &lab.ov, sizeof before) != 0) {
            sl_lab_key_words(key, what, sizeof what);
            /* The overlays are the viewer's: a step that toggled one would
             * flip it back and forth as PgDn and PgUp pass. */
            FAIL_AT(p, p->key_line[K_KEYS], "[step] key 'keys': key %s does not change the "
                    "picture: expected keys that do (compare = true for the compare view; the "
                    "viewer's own overlays stay)", what);
            return;
        }
    }
    if (!sl_mode_is_geometry(lab.s.mode) && !sl_reference_supports(&lab.s.scene)) {
        int mode_key = K_FIELD + sl_field_index(sl_field_by_key("mode"));
        int line = p->key_line[mode_key] ? p->key_line[mode_key] : d->st.line;
        char geo[SL_MODE_LIST_MAX];
        FAIL_AT(p, line, "[step] mode %s needs the sphere: scene '%.60s' has no per-pixel "
                "reference: expected %s, or a scene that shows the sphere",
                sl_mode_name(lab.s.mode), lab.s.scene.name,
                sl_mode_geometry_list(geo, sizeof geo));
        return;
    }
    d->st.state = lab.s;
    d->st.state.tour_step = 0;
    int count = sl_tour_count(p->t);
    if (count == SL_TOUR_MAX_STEPS)
        FAIL_AT(p, d->st.line, "more than %d steps: expected at most %d (split the tour)",
                SL_TOUR_MAX_STEPS, SL_TOUR_MAX_STEPS);
    else if (!sl_tour_add_step(p->t, &d->st))
        FAIL_AT(p, d->st.line, "out of memory for step %d", count + 1);
}

/* ---- lines ---- */

static const sl_ini_titled sections = {"tour", "step", SEC_TOUR, SEC_STEP, draft_end,
                                       draft_begin};

static void header(void *ctx, const char *text)
{
    tour_parse *p = ctx;
    sl_ini_titled_header(&sections, &p->at, &p->tour_line, p, text);
}

/* ---- values ---- */

/* "22-23", "3, 20", "10, 13, 23": slide numbers and ranges, written back
 * with ", " between them. */
static void value_slides(tour_parse *p, const char *v)
{
    sl_tour_step *st = &p->d.st;
    char buf[200], out[sizeof st->slides];
    snprintf(buf, sizeof buf, "%s", v);
    size_t olen = 0;
    int items = 0;
    out[0] = '\0';
    char *save = NULL;
    for (char *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        while (*tok == ' ' || *tok == '\t')
            tok++;
        for (size_t k = strlen(tok); k && (tok[k - 1] == ' ' || tok[k - 1] == '\t');)
            tok[--k] = '\0';
        char *dash = strchr(tok, '-');
        long a, b;
        bool ok;
        if (dash) {
            *dash = '\0';
            ok = sl_whole_long(tok, 1, TOUR_MAX_SLIDE, &a) &&
                 sl_whole_long(dash + 1, 1, TOUR_MAX_SLIDE, &b) && a < b;
        } else {
            ok = sl_whole_long(tok, 1, TOUR_MAX_SLIDE, &a);
            b = a;
        }
        if (!ok) {
            FAIL(p, "[step] key 'slides' = '%.40s': expected slide numbers from 1 to %d, each N "
                 "or N-M with N < M, separated by commas (22-23 or 3, 20)", v, TOUR_MAX_SLIDE);
            return;
        }
        if (items == 0)
            st->first_slide = (int)a;
        const char *sep = items ? ", " : "";
        int w = a == b ? snprintf(out + olen, sizeof out - olen, "%s%ld", sep, a)
                       : snprintf(out + olen, sizeof out - olen, "%s%ld-%ld", sep, a, b);
        if (w < 0 || (size_t)w >= sizeof out - olen) {
            FAIL(p, "[step] key 'slides' = '%.40s': too many slides: expected a few numbers or "
                 "ranges", v);
            return;
        }
        olen += (size_t)w;
        st->several_slides = st->several_slides || items > 0 || a != b;
        items++;
    }
    if (items == 0)
        FAIL(p, "[step] key 'slides' is empty: expected slide numbers (22-23 or 3, 20)");
    else
        memcpy(st->slides, out, olen + 1);
}

static void value_scene(tour_parse *p, const char *v)
{
    char why[512];
    if (!*v) {
        FAIL(p, "[step] key 'scene' is empty: expected a preset or a scene file");
        return;
    }
    if (sl_scene_preset(v, &p->d.scene))
        return;
    if (!sl_path_has_dir(v) && !strchr(v, '.')) {
        char names[1024];
        FAIL(p, "[step] key 'scene' = '%.40s' is unknown: expected a scene file (a path, "
             "relative to the tour's directory) or a preset: %s", v,
             sl_scene_preset_list(names, sizeof names));
        return;
    }
    char path[4096];
    int n = sl_path_is_absolute(v) ? snprintf(path, sizeof path, "%s", v)
                        : snprintf(path, sizeof path, "%s/%s", p->dir, v);
    if (n < 0 || (size_t)n >= sizeof path) {
        FAIL(p, "[step] key 'scene' = '%.40s': the path is too long", v);
        return;
    }
    if (!sl_scene_resolve(path, &p->d.scene, why, sizeof why))
        FAIL(p, "[step] key 'scene' = '%.40s': %s", v, why);
}

static void value_step(tour_parse *p, int k, const char *key, const char *v)
{
    step_draft *d = &p->d;
    long n;
    switch (k) {
    case K_SLIDES: value_slides(p, v); break;
    case K_CAPTION:
        sl_ini_prose(&p->at, "[step]", key, v, SL_TOUR_CAPTION_MAX, d->st.caption);
        break;
    case K_LESSON:
        if (!sl_whole_long(v, 1, TOUR_MAX_LESSON, &n))
            FAIL(p, "[step] key 'lesson' = '%.40s': expected an integer from 1 to %d (the lesson's "
                 "number in the lecture's list)", v, TOUR_MAX_LESSON);
        else
            d->st.lesson = (int)n;
        break;
    case K_SCENE: value_scene(p, v); break;
    case K_KEYS: {
        char why[512] = "";
        int c = sl_keys_parse(v, d->keys, TOUR_MAX_KEYS, why, sizeof why);
        if (c < 0)
            FAIL(p, "[step] key 'keys' = '%.40s': %s", v,
                 strncmp(why, "--keys: ", 8) == 0 ? why + 8 : why);
        else
            d->nkeys = c;
        break;
    }
    }
}

/* A field of the picture (fields.h), read by the table.  A step reaches
 * the depths + reaches, and compare also takes a compare set's name
 * (compare_cells.h): that set's cells, the compare view on. */
static void value_field(tour_parse *p, const sl_field *f, const char *key, const char *v)
{
    step_draft *d = &p->d;
    char why[512];
    long n;
    sl_compare_set set;
    if (strcmp(f->key, "depth") == 0 && !sl_whole_long(v, 0, SL_LAB_MAX_DEPTH, &n)) {
        FAIL(p, "[step] key '%s' = '%.40s': expected an integer from 0 to %d", key, v,
             SL_LAB_MAX_DEPTH);
    } else if (strcmp(f->key, "compare") == 0 && sl_compare_set_parse(v, &set)) {
        d->ov.compare = true;
        d->ov.compare_set = set;
    } else if (!sl_field_read(f, v, &d->s, &d->ov, why, sizeof why)) {
        if (strcmp(f->key, "compare") == 0)
            FAIL(p, "[step] key '%s' = '%.40s': expected true, false or a compare set (%s)", key,
                 v, sl_compare_set_list());
        else
            FAIL(p, "[step] key '%s' = '%.40s': %s", key, v, why);
    }
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    (void)section; /* the reader tracked it, with its line */
    tour_parse *p = user;
    if (p->at.failed)
        return 0;
    if (p->at.section == SEC_TOUR) {
        if (strcmp(name, "title") != 0) {
            FAIL(p, "[tour] has no key '%.40s': expected title", name);
            return 0;
        }
        if (p->title_seen) {
            FAIL(p, "[tour] key 'title' is given twice (first on line %d): expected it once",
                 p->title_line);
            return 0;
        }
        p->title_seen = true;
        p->title_line = p->at.line;
        char title[SL_TOUR_TITLE_MAX + 1];
        if (sl_ini_prose(&p->at, "[tour]", name, value, SL_TOUR_TITLE_MAX, title))
            sl_tour_set_title(p->t, title);
        return p->at.failed ? 0 : 1;
    }
    int k = 0;
    while (k < K_FIELD && strcmp(name, step_keys[k]) != 0)
        k++;
    const sl_field *f = k == K_FIELD ? sl_field_by_tour(name) : NULL;
    if (f)
        k = K_FIELD + sl_field_index(f);
    else if (k == K_FIELD) {
        /* The step's own keys, the fields' in the table's order, keys last. */
        char list[400];
        size_t n = 0;
        for (int i = 0; i < K_KEYS; i++)
            sl_list_add(list, sizeof list, &n, step_keys[i]);
        for (int i = 0; i < sl_field_count(); i++)
            if (sl_field_at(i)->tour)
                sl_list_add(list, sizeof list, &n, sl_field_at(i)->tour);
        sl_list_add(list, sizeof list, &n, step_keys[K_KEYS]);
        FAIL(p, "[step] has no key '%.40s': expected one of %s", name, list);
        return 0;
    }
    if (p->seen & (1ull << k)) {
        FAIL(p, "[step] key '%s' is given twice (first on line %d): expected each key once", name,
             p->key_line[k]);
        return 0;
    }
    p->seen |= 1ull << k;
    p->key_line[k] = p->at.line;
    if (f)
        value_field(p, f, name, value);
    else
        value_step(p, k, name, value);
    return p->at.failed ? 0 : 1;
}

/* ---- loading ---- */

static bool no_step(void *ctx)
{
    const tour_parse *p = ctx;
    return sl_tour_count(p->t) == 0;
}

sl_tour *sl_tour_load_text(const char *file, const char *text, size_t len, char *err,
                           size_t errlen)
{
    tour_parse *p = calloc(1, sizeof *p);
    sl_tour *t = sl_tour_new(file);
    if (!p || !t) {
        free(p);
        free(t);
        if (err && errlen)
            snprintf(err, errlen, "%s: out of memory", file);
        return NULL;
    }
    p->at = (sl_ini_where){.file = file, .section = SEC_NONE, .err = err, .errlen = errlen};
    p->t = t;
    sl_path_split(file, p->dir, sizeof p->dir);

    /* Text only, as scene files: a control byte means the wrong file. */
    const sl_ini_loop loop = {
        .text = text, .len = len, .at = &p->at, .no_section = SEC_NONE, .ctx = p,
        .what = "a tour file of [tour] and [step] sections", .sections = "[tour] or [step]",
        .header = header, .handler = handler, .end = draft_end, .empty = no_step,
        .none = "no [step] section: expected at least one step (the file is empty or holds "
                "only comments)",
    };
    bool ok = sl_ini_run(&loop);
    free(p);
    if (!ok) {
        sl_tour_free(t);
        return NULL;
    }
    sl_tour_finish(t);
    return t;
}

sl_tour *sl_tour_load_file(const char *path, char *err, size_t errlen)
{
    char *buf;
    size_t n;
    if (!sl_ini_read_file(path, "tour file", TOUR_MAX_BYTES, &buf, &n, err, errlen))
        return NULL;
    sl_tour *t = sl_tour_load_text(path, buf, n, err, errlen);
    free(buf);
    return t;
}
