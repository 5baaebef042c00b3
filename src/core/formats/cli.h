/*
 * cli.h - the command line both front ends share.
 *
 * shading-render and shading-lab take the same state flags, so a window can
 * be opened in the state a headless image shows and the other way round.
 * Parsing never prints or exits: it fills an sl_cli or returns a one-line
 * reason naming the bad value and what was expected (exit code 2 in main).
 */
#ifndef SHADING_CLI_H
#define SHADING_CLI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "core/formats/flag_values.h"
#include "core/state/depth_auto.h"
#include "core/lab/lab.h"
#include "core/scene/scene.h"

typedef enum sl_front {
    SL_FRONT_RENDER, /* shading-render */
    SL_FRONT_LAB,    /* shading-lab */
} sl_front;

/* Most keys --keys takes: far more than any lesson needs, few enough that
 * a mistyped megabyte argument is refused rather than replayed. */
#define SL_CLI_MAX_KEYS 4096

typedef struct sl_cli {
    sl_lab lab;          /* after every flag and then --keys; lab.scene is --scene's */
    int width, height;
    const char *output;  /* -o, or NULL */
    const char *scene_arg;
    bool stats;
    bool error_stats;    /* --error: --stats also prints the error figures (reference.h) */
    bool help;
    bool version;
    bool no_hud;
    int frames;          /* --frames: frames to render, >= 1 */
    const char *export_c; /* shading-render --export-c FILE.c: the state as a C program, or NULL */
    const char *save_state; /* shading-render --save-state FILE.ini: the state as a scene
                               file (state_file.h), or NULL */
    int bench_frames;    /* shading-lab --bench-frames: draw N frames, print fps, exit; 0 off */
    bool trace;          /* shading-lab --trace: a stdout line per key and per frame (tests) */
    bool depth_auto;     /* --depth auto: lab.depth is depth_auto.h's choice for the
                            size and scene given, before --keys */
    char depth_reason[SL_AUTO_REASON_MAX]; /* why lab.depth (--stats depth_reason=, the HUD) */
    const char *tour_arg; /* --tour FILE, or NULL */
    struct sl_tour *tour; /* --tour FILE, loaded (tour.h); lab.tour points at it; freed by
                             sl_cli_free */
    int tour_step;       /* --step N (the step applied before --keys), 0 without */
    bool tour_all;       /* shading-render --all: every step of --tour into --out DIR */
    const char *out_dir; /* --out DIR, or NULL */
    const char *exercise_arg;  /* --exercise FILE, or NULL */
    struct sl_exercises *exercises; /* --exercise FILE, loaded (exercise.h); lab.exercises
                                       points at it; freed by sl_cli_free */
    int exercise_step;   /* --step N with --exercise (not --tour): the exercise shown and
                            graded; 0 without --step (the first is shown, --check grades the
                            one the state names, else all) */
    const char *check_arg; /* shading-render --check STATE.ini, or NULL */
    char not_with_check[48]; /* the first flag given that is not --exercise, --step or
                                --check: --check grades the saved state as it is, so
                                any other flag would be ignored (refused instead) */
    int check_named;     /* the exercise --check's state names ([view] exercise = ID), by
                            number; 0 when it names none */
    sl_lab check;        /* --check's saved state, loaded as --scene loads it */
    int check_width, check_height; /* its [view] size, else --size's */
} sl_cli;

/* Parses argv.  True on success; false with err set for bad usage (and
 * nothing left to free).  After a success, sl_cli_free releases what the
 * parse loaded (the tour). */
bool sl_cli_parse(int argc, char **argv, sl_front front, sl_cli *out, char *err, size_t errlen);
void sl_cli_free(sl_cli *cli);

#endif
