#!/usr/bin/env bash
# test_export.sh - an exported C program builds, runs and draws what
# shading-render draws.
#   test_export.sh RENDER COMPARE OUTDIR NAME [--expect-fail] -- ARGS... [-- RENDER_ARGS...]
# Exports ARGS with --export-c, compiles the program twice with cc -Wall
# -Wextra -Werror (headless with -DSHADING_EXPORT_HEADLESS -lOSMesa -lm,
# and the GLUT window version), runs the headless one, and compares its
# PPM with shading-render's PNG of the same ARGS (or of RENDER_ARGS when
# given: a negative control renders something else and must differ).
set -euo pipefail
render=$1 compare=$2 outdir=$3 name=$4
shift 4
expect_fail=0
if [ "${1:-}" = --expect-fail ]; then expect_fail=1; shift; fi
[ "${1:-}" = -- ] && shift
args=() other=()
while (($#)) && [ "$1" != -- ]; do args+=("$1"); shift; done
if (($#)); then shift; other=("$@"); fi
((${#other[@]})) || other=("${args[@]}")
cc=${CC:-cc}
dir=$outdir/$name
rm -rf "$dir"
mkdir -p "$dir"
"$render" "${args[@]}" --export-c "$dir/$name.c"
"$cc" -std=c99 -Wall -Wextra -Werror -DSHADING_EXPORT_HEADLESS "$dir/$name.c" -o "$dir/headless" -lOSMesa -lm
if [ -e /usr/include/GL/glut.h ]; then
  "$cc" -std=c99 -Wall -Wextra -Werror "$dir/$name.c" -o "$dir/window" -lglut -lGL -lm
fi
# The program takes exactly one argument.
if "$dir/headless" >/dev/null 2>&1; then echo "FAIL: the program ran without an output path"; exit 1; fi
"$dir/headless" "$dir/exported.ppm"
"$render" "${other[@]}" -o "$dir/rendered.png"
set +e
"$compare" "$dir/exported.ppm" "$dir/rendered.png"
rc=$?
set -e
if ((expect_fail)); then
  if ((rc == 1)); then echo "negative control: differs, as it must"; exit 0; fi
  echo "FAIL: negative control matched (rc $rc)"; exit 1
fi
exit $rc
