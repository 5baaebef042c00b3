/*
 * fuzz_cli.c - libFuzzer target for the shared command line (sl_cli_parse).
 *
 * The input is an argv: arguments separated by NUL bytes, the first byte
 * choosing the front end (even: shading-render, odd: shading-lab).  On
 * success every field must be in range; on a refusal the reason must be
 * one non-empty line, as main prints it.  Violations abort.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/formats/cli.h"
#include "core/image/image.h"
#include "core/geom/mesh.h"

static void require(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "fuzz_cli: property violated: %s\n", what);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    enum { MAX_ARGS = 64 };
    if (size < 1 || size > 65536)
        return 0;
    sl_front front = (data[0] & 1) ? SL_FRONT_LAB : SL_FRONT_RENDER;
    char *buf = malloc(size); /* data[1..] plus a final NUL */
    if (!buf)
        return 0;
    memcpy(buf, data + 1, size - 1);
    buf[size - 1] = '\0';
    char *argv[MAX_ARGS + 2];
    int argc = 0;
    argv[argc++] = "shading-render";
    for (size_t i = 0; i + 1 < size && argc <= MAX_ARGS;) {
        argv[argc++] = buf + i;
        i += strlen(buf + i) + 1;
    }
    argv[argc] = NULL;

    /* The parser may look at files (--scene FILE): that is part of what
     * it does, and a scene file read must be as safe as the rest. */
    sl_cli cli;
    char err[512];
    err[0] = '\0';
    if (sl_cli_parse(argc, argv, front, &cli, err, sizeof err)) {
        const sl_lab *l = &cli.lab;
        require(l->s.mode >= 0 && l->s.mode < SL_MODE_COUNT, "mode in range");
        require(l->s.depth >= 0 && l->s.depth <= SL_MESH_MAX_DEPTH, "depth in [0, SL_MESH_MAX_DEPTH]");
        require(l->s.depth <= l->max_depth, "depth <= max_depth");
        require(l->s.rot_x >= 0.0f && l->s.rot_x < 360.0f, "rot_x in [0, 360)");
        require(l->s.rot_y >= 0.0f && l->s.rot_y < 360.0f, "rot_y in [0, 360)");
        require(cli.width >= 1 && cli.width <= SL_IMAGE_MAX_DIM && cli.height >= 1 &&
                    cli.height <= SL_IMAGE_MAX_DIM,
                "size within the image limits");
        require((unsigned long long)cli.width * (unsigned long long)cli.height * 3ull <=
                    SL_IMAGE_MAX_BYTES,
                "size within the byte limit");
        require(cli.frames >= 1, "frames >= 1");
        require(l->s.path >= 0 && l->s.path < SL_DRAW_COUNT, "draw path in range");
        require(sl_scene_validate(&l->s.scene, err, sizeof err), "the scene validates");
    } else {
        require(err[0] != '\0', "a refusal has a reason");
        require(strchr(err, '\n') == NULL, "the reason is one line");
    }
    free(buf);
    return 0;
}
