/* exercise_file.c - exercise files, read with libinih (see exercise.h): the
 * reader's side of the exercise module, as tour_file.c is the tour's.  It
 * sits above the key handler (it replays the answer with sl_lab_key).
 *
 * The start state is a tour step's keys, so tour_file.c reads it: the
 * exercise's state keys and its slides go into a one-step tour text whose
 * lines keep their numbers in this file (blank lines between them), and
 * sl_tour_load_text parses, checks and replays them with the tour's own
 * defaults and messages ("[step]" becomes "[exercise]").  The rest --
 * id, prompt, answer, allow, thresholds, hints -- is read here.
 *
 * The reading follows tour_file.c: inih splits sections and key = value
 * pairs, fed line by line by a reader that first checks what inih would
 * take loosely (text only, line length, headers, "key = value"), because
 * Debian's inih does not give its handler the line number.  Over 500
 * lines: one format's keys, checks and messages. */
#include "core/lab/exercise.h"
#include "core/formats/ini_lines.h"
#include "core/lab/exercise_fields.h"
#include "core/math/parse.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/panel.h"
#include "core/light/reference.h"
#include "core/lab/tour.h"
#include "core/formats/exercise_file.h"
#include "core/formats/tour_file.h"
#include "core/lab/keys.h"

/* An exercise file is a few pages of text; a megabyte is a mistake. */
#define EXERCISE_MAX_BYTES (1u << 20)
/* Keys an answer may replay: an exercise needs a handful, a depth or a
 * colour a few dozen. */
#define EXERCISE_MAX_KEYS 256

enum { SEC_NONE, SEC_TITLE, SEC_EXERCISE };

/* The keys of an [exercise]: the state keys (and slides) go to the tour's
 * reader, the others are read here. */
enum { K_ID, K_SLIDES, K_PROMPT, K_ANSWER, K_ALLOW, K_RMSE, K_MAX, K_HINT, K_SIZE,
       K_SCENE, K_MODE, K_COMPARED, K_DEPTH, K_ROTATE, K_POLYGON, K_KEYS, K_COMPARE, K_COUNT };
static const char *const ex_keys[K_COUNT] = {
    "id",   "slides", "prompt",   "answer", "allow",  "rmse",    "max",  "hint", "size",
    "scene", "mode",  "compared", "depth",  "rotate", "polygon", "keys", "compare"};
#define K_FIRST_STATE K_SCENE

typedef struct ex_parse {
    sl_ini_where at;           /* file, line, section, failure */
    int title_line;            /* of [exercises], 0 while none */
    bool title_seen;
    unsigned seen;             /* keys of the current exercise given, one bit each */
    int key_line[K_COUNT];
    /* The state keys and slides as written, for the tour's reader. */
    char value[K_COUNT][200];
    sl_exercises *x;
    sl_exercise e;
} ex_parse;

/* A message at a line (ini_lines.h), or at the line being read. */
#define FAIL_AT(p, line, ...) sl_ini_fail_at(&(p)->at, (line), __VA_ARGS__)
#define FAIL(p, ...) FAIL_AT((p), (p)->at.line, __VA_ARGS__)

/* ---- values read here ---- */

static void value_id(ex_parse *p, const char *v)
{
    size_t n = strlen(v);
    bool ok = n >= 1 && n <= SL_EXERCISE_ID_MAX;
    for (size_t i = 0; ok && i < n; i++)
        ok = (v[i] >= 'a' && v[i] <= 'z') || (v[i] >= '0' && v[i] <= '9') || v[i] == '-' ||
             v[i] == '_';
    if (!ok) {
        FAIL(p, "[exercise] key 'id' = '%.40s': expected 1 to %d characters of a-z, 0-9, - and _ "
             "(a short name: w-directional)", v, SL_EXERCISE_ID_MAX);
        return;
    }
    int other = sl_exercise_find(p->x, v);
    if (other) {
        FAIL(p, "[exercise] key 'id' = '%.40s' names exercise %d already (line %d): expected "
             "each id once", v, other, sl_exercise_at(p->x, other)->line);
        return;
    }
    memcpy(p->e.id, v, n + 1);
}

/* ---- allow: the graded fields by name (exercise_fields.h) ---- */

/* "light0.position.w", "light.specular", "material.shininess", "depth",
 * "light0.enabled", "mode". */
static bool allow_one(const char *item, sl_exercise_allow *out)
{
    return sl_exercise_field_parse(item, &out->kind, &out->light, &out->channel);
}

static void value_allow(ex_parse *p, const char *v)
{
    sl_exercise *e = &p->e;
    if (strcmp(v, "none") == 0) {
        e->allow_count = 0;
        return;
    }
    char buf[256];
    snprintf(buf, sizeof buf, "%s", v);
    char *save = NULL;
    int count = 0;
    for (char *tok = strtok_r(buf, ", \t", &save); tok; tok = strtok_r(NULL, ", \t", &save)) {
        if (count == SL_EXERCISE_MAX_ALLOW) {
            FAIL(p, "[exercise] key 'allow' names more than %d numbers: expected at most %d "
                 "(light.specular names every light's)", SL_EXERCISE_MAX_ALLOW,
                 SL_EXERCISE_MAX_ALLOW);
            return;
        }
        if (!allow_one(tok, &e->allow[count])) {
            FAIL(p, "[exercise] key 'allow' = '%.40s': '%.40s' is not a field of the state: "
                 "expected none or names such as light0.position.w, light.specular, "
                 "material.shininess, model.ambient, light0.enabled, lighting, mode, depth "
                 "(docs/exercises.md lists them)", v, tok);
            return;
        }
        count++;
    }
    if (count == 0) {
        FAIL(p, "[exercise] key 'allow' is empty: expected none or the panel numbers the "
             "student may change");
        return;
    }
    e->allow_count = count;
}

/* "W H": the size both pictures are graded at, whatever the state names. */
static void value_size(ex_parse *p, const char *v)
{
    char a[32], b[32], extra[2];
    long w, h;
    if (sscanf(v, "%31s %31s %1s", a, b, extra) != 2 || !sl_whole_long(a, 16, 2048, &w) ||
        !sl_whole_long(b, 16, 2048, &h)) {
        FAIL(p, "[exercise] key 'size' = '%.40s': expected W H, two integers from 16 to 2048 "
             "(the pixels both pictures are graded at)", v);
        return;
    }
    p->e.width = (int)w;
    p->e.height = (int)h;
}

/* ---- an exercise: checked, its start read by the tour, its answer replayed ---- */

/* The loop's begin (sl_ini_titled), so it takes the parse as void *. */
static void exercise_begin(void *ctx)
{
    ex_parse *p = ctx;
    memset(&p->e, 0, sizeof p->e);
    p->e.line = p->at.line;
    p->e.width = p->e.height = SL_EXERCISE_DEFAULT_SIZE;
    p->seen = 0;
    memset(p->key_line, 0, sizeof p->key_line);
}

/* The start state through the tour's reader: a one-step tour whose lines
 * are this file's line numbers.  False with the tour's message, its
 * section named as this file's, in p->at.err. */
static bool read_start(ex_parse *p, sl_lab *lab)
{
    sl_exercise *e = &p->e;
    int last = e->line;
    for (int k = K_SLIDES; k < K_COUNT; k++)
        if ((k == K_SLIDES || k >= K_FIRST_STATE) && p->key_line[k] > last)
            last = p->key_line[k];
    /* A line each, the caption after them all; "key=value" is never
     * longer than the line it was read from. */
    size_t cap = (size_t)last * 2 + 64 + (K_COUNT - K_FIRST_STATE + 1) * 220;
    char *text = malloc(cap);
    if (!text) {
        FAIL_AT(p, e->line, "out of memory reading exercise %d", sl_exercises_count(p->x) + 1);
        return false;
    }
    size_t n = 0;
    for (int line = 1; line <= last; line++) {
        const char *put = NULL;
        int key = -1;
        if (line == e->line)
            put = "[step]";
        for (int k = K_SLIDES; !put && k < K_COUNT; k++)
            if ((k == K_SLIDES || k >= K_FIRST_STATE) && p->key_line[k] == line)
                key = k, put = p->value[k];
        if (key >= 0)
            n += (size_t)snprintf(text + n, cap - n, "%s=%s\n", ex_keys[key], put);
        else
            n += (size_t)snprintf(text + n, cap - n, "%s\n", put ? put : "");
    }
    n += (size_t)snprintf(text + n, cap - n, "caption=exercise\n");
    char err[512] = "";
    sl_tour *t = sl_tour_load_text(p->at.file, text, n, err, sizeof err);
    free(text);
    if (!t) {
        /* The message is the tour's: it names the line; the section is this file's. */
        char *step = strstr(err, "[step]");
        if (!p->at.failed) {
            p->at.failed = true;
            if (p->at.err && p->at.errlen) {
                if (step)
                    snprintf(p->at.err, p->at.errlen, "%.*s[exercise]%s", (int)(step - err), err,
                             step + strlen("[step]"));
                else
                    snprintf(p->at.err, p->at.errlen, "%s", err);
            }
        }
        return false;
    }
    sl_lab_init(lab);
    sl_tour_apply(t, 1, lab);
    lab->s.tour_step = 0;
    lab->start = lab->s;
    e->start = lab->s;
    snprintf(e->slides, sizeof e->slides, "%s", sl_tour_slides(t, 1));
    e->first_slide = sl_tour_first_slide(t, 1);
    e->compare = lab->ov.compare;
    e->compare_set = lab->ov.compare_set;
    sl_tour_free(t);
    return true;
}

/* The answer's keys on the start state: the target.  As a tour step's
 * keys, a key must change the picture: an overlay, saving, quitting and
 * the tour's and exercises' own keys are refused. */
static bool read_answer(ex_parse *p, sl_lab *lab)
{
    sl_exercise *e = &p->e;
    const int line = p->key_line[K_ANSWER];
    int keys[EXERCISE_MAX_KEYS];
    char why[512] = "";
    int count = sl_keys_parse(e->answer, keys, EXERCISE_MAX_KEYS, why, sizeof why);
    if (count < 0) {
        FAIL_AT(p, line, "[exercise] key 'answer' = '%.40s': %s", e->answer,
                strncmp(why, "--keys: ", 8) == 0 ? why + 8 : why);
        return false;
    }
    if (count == 0) {
        FAIL_AT(p, line, "[exercise] key 'answer' is empty: expected the keys that solve the "
                "exercise from its start (--keys syntax)");
        return false;
    }
    sl_state before_all;
    memcpy(&before_all, &lab->s, sizeof before_all);
    for (int i = 0; i < count; i++) {
        int key = keys[i];
        char what[96];
        sl_overlays before;
        memcpy(&before, &lab->ov, sizeof before);
        bool walks = key == SL_KEY_PAGE_DOWN || key == SL_KEY_PAGE_UP ||
                     key == SL_KEY_EXERCISE_NEXT || key == SL_KEY_EXERCISE_PREV ||
                     key == SL_KEY_EXERCISE_HINT;
        /* The window refuses a reference or error key on a scene without
         * a sphere (lab.c): the answer would leave the mode as it was. */
        sl_mode asked;
        if (sl_mode_for_key(key, &asked) && !sl_mode_is_geometry(asked) &&
            !sl_reference_supports(&lab->s.scene)) {
            char geo[SL_MODE_LIST_MAX];
            FAIL_AT(p, line, "[exercise] key 'answer': mode %s needs the sphere: the target's "
                    "scene '%.60s' has no per-pixel reference, and the window refuses key %c "
                    "there: expected %s",
                    sl_mode_name(asked), lab->s.scene.name, key,
                    sl_mode_geometry_list(geo, sizeof geo));
            return false;
        }
        sl_action a = walks ? (sl_action){0, NULL} : sl_lab_key(lab, key);
        if (walks || (a.flags & (SL_ACT_SAVE | SL_ACT_QUIT)) ||
            memcmp(&before, &lab->ov, sizeof before) != 0) {
            sl_lab_key_words(key, what, sizeof what);
            FAIL_AT(p, line, "[exercise] key 'answer': key %s does not change the picture: "
                    "expected keys that do (the overlays, the tour and the exercises are the "
                    "viewer's)", what);
            return false;
        }
    }
    if (!sl_mode_is_geometry(lab->s.mode) && !sl_reference_supports(&lab->s.scene)) {
        char geo[SL_MODE_LIST_MAX];
        FAIL_AT(p, line, "[exercise] key 'answer': mode %s needs the sphere: the target's scene "
                "'%.60s' has no per-pixel reference: expected %s",
                sl_mode_name(lab->s.mode), lab->s.scene.name,
                sl_mode_geometry_list(geo, sizeof geo));
        return false;
    }
    /* Keys that come back to where they started (p p) ask nothing. */
    if (memcmp(&before_all, &lab->s, sizeof before_all) == 0) {
        FAIL_AT(p, line, "[exercise] key 'answer' = '%.40s' leaves the start's picture as it "
                "was: expected keys that change it (the target is the start with the answer "
                "pressed)", e->answer);
        return false;
    }
    /* The answer is the contract's example: what it changes, `allow`
     * must give the student (docs/design.md, "Exercises and grading"). */
    char locked[SL_EXERCISE_LINE_MAX];
    if (sl_exercise_locked(e, &lab->s, locked, sizeof locked)) {
        char where[48] = "an allow line";
        if (p->key_line[K_ALLOW])
            snprintf(where, sizeof where, "allow (line %d)", p->key_line[K_ALLOW]);
        FAIL_AT(p, line, "[exercise] key 'answer' = '%.40s' changes a field its allow does not "
                "list (%s): expected %s to name it", e->answer, locked, where);
        return false;
    }
    e->target = lab->s;
    return true;
}

/* Also the loop's end, so it takes the parse as void *. */
static void exercise_end(void *ctx)
{
    ex_parse *p = ctx;
    if (p->at.failed || p->at.section != SEC_EXERCISE)
        return;
    sl_exercise *e = &p->e;
    static const int required[] = {K_ID, K_SLIDES, K_PROMPT, K_ANSWER, K_RMSE, K_MAX};
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
        int k = required[i];
        if (!(p->seen & (1u << k))) {
            FAIL_AT(p, e->line, "[exercise] lacks key '%s': expected every exercise to give "
                    "its id, slides, prompt, answer, rmse and max", ex_keys[k]);
            return;
        }
    }
    /* The lab is large: on the heap, not the stack (the fuzzer's threads). */
    sl_lab *lab = malloc(sizeof *lab);
    if (!lab) {
        FAIL_AT(p, e->line, "out of memory reading exercise %d", sl_exercises_count(p->x) + 1);
        return;
    }
    bool ok = read_start(p, lab) && read_answer(p, lab);
    free(lab);
    if (!ok)
        return;
    int count = sl_exercises_count(p->x);
    if (count == SL_EXERCISE_MAX)
        FAIL_AT(p, e->line, "more than %d exercises: expected at most %d (split the file)",
                SL_EXERCISE_MAX, SL_EXERCISE_MAX);
    else if (!sl_exercises_add(p->x, e))
        FAIL_AT(p, e->line, "out of memory for exercise %d", count + 1);
}

/* ---- lines ---- */

static const sl_ini_titled sections = {"exercises", "exercise", SEC_TITLE, SEC_EXERCISE,
                                       exercise_end, exercise_begin};

static void header(void *ctx, const char *text)
{
    ex_parse *p = ctx;
    sl_ini_titled_header(&sections, &p->at, &p->title_line, p, text);
}

static void value_exercise(ex_parse *p, int k, const char *key, const char *v)
{
    sl_exercise *e = &p->e;
    double d;
    long n;
    switch (k) {
    case K_ID: value_id(p, v); break;
    case K_PROMPT:
        sl_ini_prose(&p->at, "[exercise]", key, v, SL_EXERCISE_TEXT_MAX, e->prompt);
        break;
    case K_HINT:
        sl_ini_prose(&p->at, "[exercise]", key, v, SL_EXERCISE_TEXT_MAX,
                     e->hints[e->hint_count++]);
        break;
    case K_ANSWER:
        if (strlen(v) > SL_EXERCISE_ANSWER_MAX)
            FAIL(p, "[exercise] key 'answer' is %zu characters long: expected at most %d",
                 strlen(v), SL_EXERCISE_ANSWER_MAX);
        else
            memcpy(e->answer, v, strlen(v) + 1); /* replayed when the section ends */
        break;
    case K_ALLOW: value_allow(p, v); break;
    case K_SIZE: value_size(p, v); break;
    case K_RMSE:
        if (!sl_whole_double(v, 0.0, 255.0, &d))
            FAIL(p, "[exercise] key 'rmse' = '%.40s': expected a number from 0 to 255 (8-bit "
                 "levels: pass when the picture's RMSE is at most this)", v);
        else
            e->rmse = d;
        break;
    case K_MAX:
        if (!sl_whole_long(v, 0, 255, &n))
            FAIL(p, "[exercise] key 'max' = '%.40s': expected an integer from 0 to 255 (8-bit "
                 "levels: pass when no channel differs by more)", v);
        else
            e->max = (int)n;
        break;
    default:
        /* slides and the state keys: the tour's reader checks them when
         * the section ends; the reader cut lines to fit, so they fit here. */
        snprintf(p->value[k], sizeof p->value[k], "%s", v);
        break;
    }
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    (void)section; /* the reader tracked it, with its line */
    ex_parse *p = user;
    if (p->at.failed)
        return 0;
    if (p->at.section == SEC_TITLE) {
        if (strcmp(name, "title") != 0) {
            FAIL(p, "[exercises] has no key '%.40s': expected title", name);
            return 0;
        }
        if (p->title_seen) {
            FAIL(p, "[exercises] key 'title' is given twice: expected it once");
            return 0;
        }
        p->title_seen = true;
        char title[SL_EXERCISE_TITLE_MAX + 1];
        if (p->at.cut || !*value || strlen(value) > SL_EXERCISE_TITLE_MAX) {
            FAIL(p, "[exercises] key 'title' = '%.40s': expected text of 1 to %d characters, no "
                 "';' or '#'", value, SL_EXERCISE_TITLE_MAX);
            return 0;
        }
        snprintf(title, sizeof title, "%s", value);
        for (const char *c = title; *c; c++) {
            if ((unsigned char)*c < 0x20 || (unsigned char)*c > 0x7e) {
                FAIL(p, "[exercises] key 'title': byte 0x%02x: expected printable ASCII",
                     (unsigned char)*c);
                return 0;
            }
        }
        sl_exercises_set_title(p->x, title);
        return 1;
    }
    int k = 0;
    while (k < K_COUNT && strcmp(name, ex_keys[k]) != 0)
        k++;
    if (k == K_COUNT) {
        char list[240];
        size_t n = 0;
        for (int i = 0; i < K_COUNT; i++)
            sl_list_add(list, sizeof list, &n, ex_keys[i]);
        FAIL(p, "[exercise] has no key '%.40s': expected one of %s", name, list);
        return 0;
    }
    if (k == K_HINT) {
        if (p->e.hint_count == SL_EXERCISE_MAX_HINTS) {
            FAIL(p, "[exercise] key 'hint' is given a %dth time (first on line %d): expected at "
                 "most %d hints", SL_EXERCISE_MAX_HINTS + 1, p->key_line[k],
                 SL_EXERCISE_MAX_HINTS);
            return 0;
        }
        if (!(p->seen & (1u << k)))
            p->key_line[k] = p->at.line;
    } else {
        if (p->seen & (1u << k)) {
            FAIL(p, "[exercise] key '%s' is given twice (first on line %d): expected each key "
                 "once (hint may repeat)", name, p->key_line[k]);
            return 0;
        }
        p->key_line[k] = p->at.line;
    }
    p->seen |= 1u << k;
    value_exercise(p, k, name, value);
    return p->at.failed ? 0 : 1;
}

/* ---- loading ---- */

static bool no_exercise(void *ctx)
{
    const ex_parse *p = ctx;
    return sl_exercises_count(p->x) == 0;
}

sl_exercises *sl_exercises_load_text(const char *file, const char *text, size_t len, char *err,
                                     size_t errlen)
{
    ex_parse *p = calloc(1, sizeof *p);
    sl_exercises *x = sl_exercises_new(file);
    if (!p || !x) {
        free(p);
        free(x);
        if (err && errlen)
            snprintf(err, errlen, "%s: out of memory", file);
        return NULL;
    }
    p->at = (sl_ini_where){.file = file, .section = SEC_NONE, .err = err, .errlen = errlen};
    p->x = x;
    /* Text only, as scene files: a control byte means the wrong file. */
    const sl_ini_loop loop = {
        .text = text, .len = len, .at = &p->at, .no_section = SEC_NONE, .ctx = p,
        .what = "an exercise file of [exercises] and [exercise] sections",
        .sections = "[exercises] or [exercise]",
        .header = header, .handler = handler, .end = exercise_end, .empty = no_exercise,
        .none = "no [exercise] section: expected at least one exercise (the file is empty or "
                "holds only comments)",
    };
    bool ok = sl_ini_run(&loop);
    free(p);
    if (!ok) {
        sl_exercises_free(x);
        return NULL;
    }
    sl_exercises_finish(x);
    return x;
}

sl_exercises *sl_exercises_load_file(const char *path, char *err, size_t errlen)
{
    char *buf;
    size_t n;
    if (!sl_ini_read_file(path, "exercise file", EXERCISE_MAX_BYTES, &buf, &n, err, errlen))
        return NULL;
    sl_exercises *x = sl_exercises_load_text(path, buf, n, err, errlen);
    free(buf);
    return x;
}
