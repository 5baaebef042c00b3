/*
 * fields.h - the picture's state, one row per field: its [view] key, its
 * command-line flag, its tour key, its type, its range or names and its
 * help.  The state file (state_file.c), the flags and --help (cli.c) and
 * the tour reader (tour_file.c) read and write the fields through this
 * table only, so a new piece of picture state is one row here
 * (docs/design.md "Shape").
 */
#ifndef SHADING_FIELDS_H
#define SHADING_FIELDS_H

#include <stdbool.h>
#include <stddef.h>

#include "core/state/state.h"

typedef enum sl_field_type {
    SL_FIELD_INT,    /* an int within [lo, hi] */
    SL_FIELD_BOOL,   /* a bool: true / false (on off yes no 1 0) */
    SL_FIELD_ANGLES, /* hi floats in a row, degrees within +-1e6, kept in [0, 360) */
    SL_FIELD_NAMED,  /* an int, enum or bool holding an index into a list of names */
} sl_field_type;

/* Where the field lives: the picture's state or the overlays that show in
 * the image (compare, gizmo, plate). */
typedef enum sl_field_part { SL_FIELD_STATE, SL_FIELD_OVERLAYS } sl_field_part;

typedef struct sl_field {
    const char *key;  /* [view] key */
    const char *flag; /* the command-line flag, or NULL */
    const char *tour; /* the tour's [step] key, or NULL */
    const char *arg;  /* the flag's value in --help ("M"); NULL: the flag takes none and
                         sets a bool true */
    const char *help; /* --help's words; {names} stands for the names ("a, b or c"),
                         {range} for "lo-hi" */
    sl_field_type type;
    sl_field_part part;
    size_t offset, size;
    int lo, hi;                 /* INT: the range, hi < 0 the normalization cases' last;
                                   ANGLES: hi is the count */
    const char *(*name)(int i); /* NAMED: the name of index i, NULL past the end */
    bool none;                  /* NAMED: "none" stands for -1 */
    bool (*allowed)(int i);     /* NAMED: NULL for every index */
    const char *expected;       /* what a value is, when the type's words are not enough */
} sl_field;

int sl_field_count(void);
/* Row k, or NULL past the end. */
const sl_field *sl_field_at(int k);
/* The row of a [view] key, a tour key, or a flag ("--mode", or "--mode=x"
 * given whole); NULL when none has it. */
const sl_field *sl_field_by_key(const char *key);
const sl_field *sl_field_by_tour(const char *key);
const sl_field *sl_field_by_flag(const char *arg);
/* The row's index in the table. */
int sl_field_index(const sl_field *f);
/* What a value is, for messages: "one of fill, line", "an integer from 0
 * to 10", "true or false", or the row's own words. */
const char *sl_field_expected(const sl_field *f);
/* The names, "a, b or c", with "none" first when it stands for -1. */
const char *sl_field_names(const sl_field *f, char *buf, size_t size);
/* Reads a value into the field of s or ov; false with why ("expected
 * ...", or which number is wrong) and both untouched. */
bool sl_field_read(const sl_field *f, const char *value, sl_state *s, sl_overlays *ov, char *why,
                   size_t whylen);
/* The value as the state file writes it into buf ("" when a named field
 * holds no name). */
const char *sl_field_write(const sl_field *f, const sl_state *s, const sl_overlays *ov, char *buf,
                           size_t size);
/* Copies the field from one state and overlays to another. */
void sl_field_copy(const sl_field *f, const sl_state *from_s, const sl_overlays *from_ov,
                   sl_state *s, sl_overlays *ov);
/* The flag's --help text, its placeholders filled in. */
const char *sl_field_help(const sl_field *f, char *buf, size_t size);

#endif
