/*
 * golden_check - compares a rendered PNG with its golden, as docs/design.md says.
 *
 *   golden_check ACTUAL.png GOLDEN.png OUTDIR [--expect-fail]
 *
 * Prints one line: "exact", "drift" (with figures) or "FAIL" (with max,
 * RMSE and bad pixels), and on a failure writes OUTDIR/<name>.actual.png,
 * .expected.png, .diff.png (x16 amplified, bad pixels red) and <name>.html,
 * a page with the three side by side and the figures, and prints their
 * paths.  --expect-fail is for negative controls: the check passes
 * only when the comparison fails.  A missing golden is a failure, never
 * created here: goldens are made on purpose by scripts/update-goldens.sh.
 * Exit 0 pass, 1 fail, 2 usage or unreadable input.
 */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "core/image/golden.h"
#include "core/image/image.h"
#include "core/image/png.h"

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

/* Writes one artifact and prints its path; its name relative to the page
 * (they sit side by side in outdir), or NULL when it could not be written. */
static const char *artifact(const char *outdir, const char *file, const sl_image *img,
                            const char *label)
{
    char path[4096], err[512];
    snprintf(path, sizeof path, "%s/%s", outdir, file);
    if (!sl_png_write(path, img, err, sizeof err)) {
        printf("  %s: %s\n", label, err);
        return NULL;
    }
    printf("  %-9s %s\n", label, path);
    return file;
}

static void write_artifacts(const char *outdir, const char *name, const sl_image *a,
                            const sl_image *e, const sl_cmp_result *r)
{
    enum { GAIN = 16 };
    char path[4096], err[512];
    char actual[300], expected[300], diff[300];
    sl_golden_page page = {0};

    mkdir(outdir, 0777);
    snprintf(actual, sizeof actual, "%s.actual.png", name);
    snprintf(expected, sizeof expected, "%s.expected.png", name);
    snprintf(diff, sizeof diff, "%s.diff.png", name);
    page.name = name;
    page.result = *r;
    page.diff_gain = GAIN;
    page.actual_png = artifact(outdir, actual, a, "actual:");
    page.expected_png = artifact(outdir, expected, e, "expected:");
    sl_image d;
    if (sl_image_diff(a, e, GAIN, SL_CMP_CHANNEL_TOL, &d, err, sizeof err)) {
        page.diff_png = artifact(outdir, diff, &d, "diff:");
        sl_image_free(&d);
    }
    /* One page with the three side by side, for a person (docs/design.md,
     * "Golden images"): the PNGs alone need three viewers. */
    snprintf(path, sizeof path, "%s/%s.html", outdir, name);
    if (sl_golden_page_write(path, &page, NULL, err, sizeof err))
        printf("  page:     %s (expected, actual, diff x%d side by side)\n", path, GAIN);
    else
        printf("  page: %s\n", err);
}

int main(int argc, char **argv)
{
    if (argc < 4 || argc > 5 || (argc == 5 && strcmp(argv[4], "--expect-fail") != 0)) {
        fprintf(stderr, "usage: golden_check ACTUAL.png GOLDEN.png OUTDIR [--expect-fail]\n");
        return 2;
    }
    const bool expect_fail = argc == 5;
    char err[512];
    sl_image a = {0}, e = {0};
    if (!sl_png_read(argv[1], &a, err, sizeof err)) {
        fprintf(stderr, "golden_check: %s\n", err);
        return 2;
    }
    if (!sl_png_read(argv[2], &e, err, sizeof err)) {
        fprintf(stderr, "golden_check: %s (make goldens with scripts/update-goldens.sh)\n", err);
        sl_image_free(&a);
        return 1;
    }
    sl_cmp_result r = sl_image_compare(&a, &e);
    char name[256];
    snprintf(name, sizeof name, "%s", base_name(argv[2]));
    char *dot = strrchr(name, '.');
    if (dot)
        *dot = '\0';
    int status;
    if (r.size_mismatch) {
        printf("FAIL %s: size %dx%d, golden %dx%d\n", name, a.width, a.height, e.width, e.height);
        status = expect_fail ? 0 : 1;
    } else {
        printf("%s %s: max=%d rmse=%.4f bad_pixels=%ld bad_block=%s\n",
               r.verdict == SL_CMP_FAIL ? "FAIL" : sl_cmp_verdict_name(r.verdict), name,
               r.max_diff, r.rmse, r.bad_pixels, r.bad_block ? "yes" : "no");
        if (r.verdict == SL_CMP_FAIL && !expect_fail)
            write_artifacts(argv[3], name, &a, &e, &r);
        status = (r.verdict == SL_CMP_FAIL) == expect_fail ? 0 : 1;
    }
    if (expect_fail)
        printf("negative control %s: the comparison %s\n", status == 0 ? "passed" : "FAILED",
               status == 0 ? "rejected the altered image, as it must" : "accepted an altered image");
    sl_image_free(&a);
    sl_image_free(&e);
    return status;
}
