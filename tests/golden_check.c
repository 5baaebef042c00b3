/*
 * golden_check - compares a rendered PNG with its golden, as DESIGN.md says.
 *
 *   golden_check ACTUAL.png GOLDEN.png OUTDIR [--expect-fail]
 *
 * Prints one line: "exact", "drift" (with figures) or "FAIL" (with max,
 * RMSE and bad pixels), and on a failure writes OUTDIR/<name>.actual.png,
 * .expected.png and .diff.png (x16 amplified, bad pixels red) and prints
 * their paths.  --expect-fail is for negative controls: the check passes
 * only when the comparison fails.  A missing golden is a failure, never
 * created here: goldens are made on purpose by scripts/update-goldens.sh.
 * Exit 0 pass, 1 fail, 2 usage or unreadable input.
 */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "shading/golden.h"
#include "shading/image.h"
#include "shading/png.h"

static const char *base_name(const char *path)
{
    const char *s = strrchr(path, '/');
    return s ? s + 1 : path;
}

static void write_artifacts(const char *outdir, const char *name, const sl_image *a,
                            const sl_image *e)
{
    char path[4096], err[512];
    mkdir(outdir, 0777);
    snprintf(path, sizeof path, "%s/%s.actual.png", outdir, name);
    if (sl_png_write(path, a, err, sizeof err))
        printf("  actual:   %s\n", path);
    snprintf(path, sizeof path, "%s/%s.expected.png", outdir, name);
    if (sl_png_write(path, e, err, sizeof err))
        printf("  expected: %s\n", path);
    sl_image d;
    if (sl_image_diff(a, e, 16, SL_CMP_CHANNEL_TOL, &d, err, sizeof err)) {
        snprintf(path, sizeof path, "%s/%s.diff.png", outdir, name);
        if (sl_png_write(path, &d, err, sizeof err))
            printf("  diff:     %s (x16, red = beyond tolerance)\n", path);
        sl_image_free(&d);
    }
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
            write_artifacts(argv[3], name, &a, &e);
        status = (r.verdict == SL_CMP_FAIL) == expect_fail ? 0 : 1;
    }
    if (expect_fail)
        printf("negative control %s: the comparison %s\n", status == 0 ? "passed" : "FAILED",
               status == 0 ? "rejected the altered image, as it must" : "accepted an altered image");
    sl_image_free(&a);
    sl_image_free(&e);
    return status;
}
