/*
 * fuzz_scene.c - libFuzzer target for the scene-file parser
 * (sl_scene_load_text, src/scene_file.c).
 *
 * The input is the file's text.  A scene that loads must pass
 * sl_scene_validate (nothing GL would reject reaches the renderer); a
 * refusal must leave the output untouched and give one line that starts
 * with the file's name.  Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shading/scene.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_scene: property violated: %s\n", what);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    /* An exact-size copy, not NUL-terminated: the parser takes a length
     * and must not read past it (ASan sees it if it does). */
    char *text = malloc(size ? size : 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    sl_scene s, before;
    memset(&s, 0xA5, sizeof s);
    before = s;
    char err[512];
    err[0] = '\0';
    if (sl_scene_load_text("fuzz.ini", text, size, &s, err, sizeof err)) {
        char verr[512];
        require(sl_scene_validate(&s, verr, sizeof verr), "a loaded scene validates");
        require(memchr(s.name, '\0', sizeof s.name) != NULL, "the name is terminated");
    } else {
        require(memcmp(&s, &before, sizeof s) == 0, "a refusal leaves the scene untouched");
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
        require(strncmp(err, "fuzz.ini", 8) == 0, "the reason names the file");
    }
    free(text);
    return 0;
}
