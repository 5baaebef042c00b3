/*
 * fuzz_keys.c - libFuzzer target for the --keys parser (sl_keys_parse).
 *
 * The input is the key sequence.  Beyond "no crash", each parsed key must
 * be one the lab knows how to take (printable ASCII or a named special
 * key), the count must stay within max_keys, and a refusal must come with
 * a one-line reason: a violated property aborts, so the replay under ctest
 * fails on it as libFuzzer does.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/keys.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_keys: property violated: %s\n", what);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* A small cap makes the "too many keys" path reachable. */
    enum { MAX_KEYS = 64 };
    char *seq = malloc(size + 1);
    if (!seq)
        return 0;
    memcpy(seq, data, size);
    seq[size] = '\0';
    int keys[MAX_KEYS];
    char err[256];
    err[0] = '\0';
    int n = sl_keys_parse(seq, keys, MAX_KEYS, err, sizeof err);
    require(n >= -1 && n <= MAX_KEYS, "count within [-1, max_keys]");
    if (n < 0) {
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
    } else {
        require((size_t)n <= strlen(seq), "no more keys than characters");
    }
    for (int i = 0; i < n; i++)
        require((keys[i] >= 0x20 && keys[i] <= 0x7e) || keys[i] == SL_KEY_ESC ||
                    (keys[i] >= SL_KEY_LEFT && keys[i] <= SL_KEY_SHIFT_DOWN) ||
                    keys[i] == SL_KEY_TAB || keys[i] == SL_KEY_SHIFT_TAB,
                "every key printable or named");
    /* The same keys through the handler: the state must stay in range. */
    sl_lab lab;
    sl_lab_init(&lab);
    for (int i = 0; i < n; i++)
        (void)sl_lab_key(&lab, keys[i]);
    require(lab.s.mode >= 0 && lab.s.mode < SL_MODE_COUNT, "mode in range");
    require(lab.s.depth >= 0 && lab.s.depth <= lab.max_depth, "depth in [0, max]");
    require(lab.s.rot_x >= 0.0f && lab.s.rot_x < 360.0f, "rot_x in [0, 360)");
    require(lab.s.rot_y >= 0.0f && lab.s.rot_y < 360.0f, "rot_y in [0, 360)");
    /* Keys move lights too (Shift+arrows): GL must still accept them. */
    char verr[256];
    require(sl_scene_validate(&lab.s.scene, verr, sizeof verr), "the scene still validates");
    free(seq);
    return 0;
}
