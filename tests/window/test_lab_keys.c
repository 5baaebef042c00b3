/*
 * test_lab_keys - the key table (lab.c) and the mode table (mode.c), which
 * the help lists, against the key handler itself: every key the handler
 * answers is a row, every row does something, and the help has a line for
 * every row.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/lab.h"
#include "sl_test.h"

/* Codes past every printable key and GLUT's special keys (SL_KEY_*). */
#define KEY_SCAN_END 512

/* Does the key do anything in this state: an action, or a state change?
 * The lab is compared field by field through its bytes: sl_lab_init
 * memsets it, and sl_lab_key only assigns fields. */
static bool key_acts(const sl_lab *start, int key)
{
    sl_lab lab = *start;
    sl_action a = sl_lab_key(&lab, key);
    /* An unbound key's "no key x" note is remembered (told) and composed
     * (said): words, not an effect. */
    memcpy(lab.told, start->told, sizeof lab.told);
    memcpy(lab.said, start->said, sizeof lab.said);
    return a.flags != SL_ACT_NONE || memcmp(&lab, start, sizeof lab) != 0;
}

/* In the key table, or a mode's key in mode.h's table. */
static bool in_table(int key)
{
    sl_mode m;
    if (sl_mode_for_key(key, &m))
        return true;
    size_t n;
    const sl_key_info *t = sl_lab_keys(&n);
    for (size_t i = 0; i < n; i++)
        if (t[i].key == key)
            return true;
    return false;
}

/* A few states, so a key that acts only away from the defaults (at depth
 * 0, in another mode, turned) is seen too. */
static void states(sl_lab out[4])
{
    for (int i = 0; i < 4; i++)
        sl_lab_init(&out[i]);
    out[1].s.depth = 0;
    out[1].s.mode = SL_MODE_SUBDIVIDE;
    out[2].s.depth = out[2].max_depth;
    out[2].s.line = true;
    out[2].ov.compare = true;
    out[3].s.rot_x = 30.0f;
    out[3].s.rot_y = 300.0f;
    out[3].ov.help = true;
}

static void every_handled_key_is_in_the_table(void **state)
{
    (void)state;
    sl_lab s[4];
    states(s);
    for (int key = 0; key < KEY_SCAN_END; key++) {
        bool acts = false;
        for (int i = 0; i < 4; i++)
            acts = acts || key_acts(&s[i], key);
        if (acts && !in_table(key))
            fail_msg("key %d ('%c') is handled by sl_lab_key but missing from key_table in "
                     "src/core/lab/lab.c (or mode.c), so the help would not list it",
                     key, key > 32 && key < 127 ? key : '?');
    }
}

static void every_table_key_acts(void **state)
{
    (void)state;
    sl_lab s[4];
    states(s);
    size_t n;
    const sl_key_info *t = sl_lab_keys(&n);
    assert_true(n >= 18); /* docs/design.md's keys: 1 2 3 m + = - arrows p r h s q Esc, and c */
    for (size_t i = 0; i < n; i++) {
        bool acts = false;
        for (int k = 0; k < 4; k++)
            acts = acts || key_acts(&s[k], t[i].key);
        if (!acts)
            fail_msg("key_table lists '%s' (code %d) but sl_lab_key ignores it", t[i].name,
                     t[i].key);
    }
}

static void table_rows_are_complete_and_unique(void **state)
{
    (void)state;
    size_t n;
    const sl_key_info *t = sl_lab_keys(&n);
    for (size_t i = 0; i < n; i++) {
        assert_non_null(t[i].name);
        assert_non_null(t[i].what);
        assert_true(t[i].name[0] != '\0');
        assert_true(t[i].what[0] != '\0');
        for (size_t j = i + 1; j < n; j++)
            if (t[i].key == t[j].key)
                fail_msg("key code %d is listed twice ('%s' and '%s')", t[i].key, t[i].name,
                         t[j].name);
    }
}

/* The design's keys, spelled out once here as the contract the table must
 * keep (docs/design.md, "Keys"). */
static void design_keys_are_listed(void **state)
{
    (void)state;
    static const int design[] = {'1', '2', '3', 'm', '+', '=', '-', SL_KEY_LEFT, SL_KEY_RIGHT,
                                 SL_KEY_UP, SL_KEY_DOWN, 'p', 'r', 'h', 's', 'q', SL_KEY_ESC,
                                 'c'};
    for (size_t i = 0; i < sizeof design / sizeof design[0]; i++)
        if (!in_table(design[i]))
            fail_msg("docs/design.md's key %d is not in the key table", design[i]);
}

/* The help (overlay and --help) is generated from the tables: every key
 * and every mode appears in it, each once. */
static void help_lists_every_row(void **state)
{
    (void)state;
    sl_help_row rows[128];
    size_t n = sl_lab_help(rows, 128);
    size_t count;
    const sl_key_info *t = sl_lab_keys(&count);
    assert_true(n < 128);
    for (size_t i = 0; i < count; i++) {
        int seen = 0;
        for (size_t j = 0; j < n; j++) {
            /* The folded names are space-separated: match a whole word. */
            char keys[sizeof rows[0].keys + 2];
            keys[0] = ' ';
            strcpy(keys + 1, rows[j].keys);
            strcat(keys, " ");
            char word[40];
            snprintf(word, sizeof word, " %s ", t[i].name);
            if (strstr(keys, word) && strcmp(rows[j].what, t[i].what) == 0)
                seen++;
        }
        if (seen != 1)
            fail_msg("key '%s' appears %d times in the help", t[i].name, seen);
    }
    for (int m = 0; m < SL_MODE_COUNT; m++) {
        const sl_mode_info *mi = sl_mode_at((sl_mode)m);
        bool seen = false;
        for (size_t j = 0; j < n; j++)
            seen = seen || (rows[j].keys[0] == mi->key && rows[j].what == mi->help);
        if (!seen)
            fail_msg("mode %s (key %c) is not in the help", mi->name, mi->key);
    }
}

static const struct CMUnitTest lab_keys_tests[] = {
    cmocka_unit_test(help_lists_every_row),
    cmocka_unit_test(every_handled_key_is_in_the_table),
    cmocka_unit_test(every_table_key_acts),
    cmocka_unit_test(table_rows_are_complete_and_unique),
    cmocka_unit_test(design_keys_are_listed),
};

SL_TEST_MAIN(lab_keys_tests)
