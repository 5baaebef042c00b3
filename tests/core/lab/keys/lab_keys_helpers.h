/*
 * lab_keys_helpers.h - a lab opened on a preset and a run of keys, for
 * the key handler's tests (test_light_named.c, test_lessons_show.c).
 */
#ifndef SHADING_LAB_KEYS_HELPERS_H
#define SHADING_LAB_KEYS_HELPERS_H

#include "core/lab/lab.h"
#include "sl_test.h"

/* The lab as sl_lab_init makes it, showing preset (and r returning to it). */
static inline sl_lab lab_in(const char *preset)
{
    sl_lab lab;
    sl_lab_init(&lab);
    sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_lab_set_scene(&lab, &s);
    return lab;
}

/* Presses each key of keys; the last key's message. */
static inline const char *press(sl_lab *lab, const char *keys)
{
    const char *m = NULL;
    for (const char *k = keys; *k; k++)
        m = sl_lab_key(lab, *k).message;
    return m;
}

#endif
