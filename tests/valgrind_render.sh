#!/usr/bin/env bash
# shading-render under valgrind memcheck:
#   valgrind_render.sh RENDER SUPPRESSIONS ARGS...
# Fails on any memory error and on any definitely or indirectly lost block
# that tests/valgrind.supp does not explain (those are the GL driver's own),
# and when the run does not write its PNG.
set -u
render=$1 supp=$2
shift 2
command -v valgrind >/dev/null || { echo "FAIL: valgrind is not installed (scripts/packages.txt)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
valgrind --error-exitcode=3 --leak-check=full --show-leak-kinds=definite,indirect \
  --errors-for-leak-kinds=definite,indirect --num-callers=40 --suppressions="$supp" \
  --log-file="$tmp/vg.log" "$render" "$@" -o "$tmp/out.png"
rc=$?
grep -E "ERROR SUMMARY|definitely lost:|indirectly lost:|suppressed:" "$tmp/vg.log" | sed 's/^==[0-9]*== *//'
if [ $rc -ne 0 ]; then
  cat "$tmp/vg.log"
  echo "FAIL: shading-render $* under valgrind exited $rc (3: memcheck found errors or leaks)"
  exit 1
fi
[ -s "$tmp/out.png" ] || { echo "FAIL: no image written"; exit 1; }
echo "ok: shading-render $* is clean under memcheck"
