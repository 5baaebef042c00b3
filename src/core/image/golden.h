/*
 * golden.h - the golden-image comparison of docs/design.md ("Golden images"):
 * an exact hash, a per-channel tolerance, a bad-pixel budget, 3x3 blocks,
 * the amplified diff image and the failure page.
 *
 * Conventions as in image.h: false on failure with a one-line reason in
 * err, never a print, exit or abort.
 */
#ifndef SHADING_GOLDEN_H
#define SHADING_GOLDEN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "core/image/file_write.h"
#include "core/image/image.h"

/* The golden comparison of docs/design.md: a pixel is bad when any channel
 * differs by more than SL_CMP_CHANNEL_TOL; the comparison fails when bad
 * pixels exceed SL_CMP_BAD_BUDGET or any 3x3 block is all bad. */
#define SL_CMP_CHANNEL_TOL 2
#define SL_CMP_BAD_BUDGET 16

typedef enum sl_cmp_verdict {
    SL_CMP_EXACT = 0, /* decoded pixels identical */
    SL_CMP_DRIFT,     /* differs, but within the tolerance and budget */
    SL_CMP_FAIL,      /* differs beyond tolerance (or sizes differ) */
} sl_cmp_verdict;

typedef struct sl_cmp_result {
    sl_cmp_verdict verdict;
    bool size_mismatch;
    int max_diff;          /* largest channel difference, 0..255 */
    double rmse;           /* over all channels, in 8-bit levels */
    long bad_pixels;       /* pixels with a channel beyond the tolerance */
    bool bad_block;        /* some 3x3 block is bad in all 9 pixels */
    uint64_t hash_actual;  /* FNV-1a 64 of the decoded pixels */
    uint64_t hash_expected;
} sl_cmp_result;

/* Compares two images; never fails (a size mismatch is a FAIL verdict). */
sl_cmp_result sl_image_compare(const sl_image *actual, const sl_image *expected);
/* Same, with an explicit per-channel tolerance and bad-pixel budget. */
sl_cmp_result sl_image_compare_tol(const sl_image *actual, const sl_image *expected,
                                   int channel_tol, long bad_budget);
const char *sl_cmp_verdict_name(sl_cmp_verdict v); /* "exact" "drift" "fail" */

/* Amplified difference image: each channel |a-b| * gain, clamped, and bad
 * pixels (beyond tol) marked in pure red so a person sees where.  Images
 * must be the same size (false otherwise). */
bool sl_image_diff(const sl_image *a, const sl_image *b, int gain, int tol, sl_image *out,
                   char *err, size_t errlen);

/* FNV-1a 64 of the size (little-endian 32-bit width, height) and the
 * pixels: equal hashes mean an exact match, on any machine. */
uint64_t sl_image_hash(const sl_image *img);

/* The page a failed golden comparison leaves beside its images: expected,
 * actual and the amplified diff side by side, and the figures.  The image
 * names are links relative to the page (the page sits beside them). */
typedef struct sl_golden_page {
    const char *name;         /* the test's name, the page's title */
    const char *expected_png; /* relative to the page; NULL: none written */
    const char *actual_png;
    const char *diff_png;
    int diff_gain;            /* the amplification of diff_png */
    sl_cmp_result result;
} sl_golden_page;

/* Writes the page as HTML into f (pure: touches nothing else); false when
 * a write to f fails.  Text is HTML-escaped and links percent-encoded, so
 * any file name makes a valid page. */
bool sl_golden_page_emit(FILE *f, const sl_golden_page *page);
/* Writes the page to path through sl_write_file (atomically; fail as
 * there, may be NULL). */
bool sl_golden_page_write(const char *path, const sl_golden_page *page, sl_write_fail *fail,
                          char *err, size_t errlen);

#endif
