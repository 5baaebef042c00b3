/*
 * cli_usage.h - --help: the state flags from the picture's field table
 * (fields.h) and the front ends' own, then the window's keys from the key
 * table, so the text is the flags and keys the program takes.  README's
 * copy is checked against it (tests/check_readme_help.sh).
 */
#ifndef SHADING_CLI_USAGE_H
#define SHADING_CLI_USAGE_H

#include <stdio.h>

#include "core/formats/cli.h"

void sl_cli_usage(FILE *f, sl_front front);

#endif
