#!/usr/bin/env bash
# scripts/update-goldens.sh remakes the goldens from the table CMake parsed
# (BUILD_DIR/golden_cases.tsv), into a scratch directory, and each remade
# image passes golden_check against its golden as ctest's own golden run
# does (exact, or within the drift a golden may show).
#   check_update_goldens.sh SOURCE_DIR BUILD_DIR GOLDEN_CHECK
# Takes a handful of cases of different kinds (modes, named keys, a size,
# a camera, line mode): a case whose arguments were split or lost gives
# another picture and fails here.
set -u
src=$1 build=$2 check=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/update-goldens.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
pattern='^(flat-line-r0_0|subdivide-d3-fill-320x200|keys-subdivide-d3-r20_30|keys-point-brass-d4|camera-orbit-spot-d4|cut-open-two-sided-d3)$'
if ! BUILD_DIR=$build GOLDEN_OUT=$tmp "$src/scripts/update-goldens.sh" "$pattern" >"$tmp/log" 2>&1; then
  echo "update-goldens.sh failed:"; cat "$tmp/log"; exit 1
fi
want=$(cut -f1 "$build/golden_cases.tsv" | grep -Ec -- "$pattern")
made=$(find "$tmp" -maxdepth 1 -name '*.png' | wc -l)
if [ "$want" -lt 3 ] || [ "$made" -ne "$want" ]; then
  echo "expected $want goldens (at least 3) from the table, update-goldens.sh made $made"; cat "$tmp/log"; exit 1
fi
bad=0
for f in "$tmp"/*.png; do
  n=$(basename "$f")
  if ! "$check" "$f" "$src/golden_images/$n" "$tmp/check" >"$tmp/check.log" 2>&1; then
    echo "remade $n does not match golden_images/$n:"; cat "$tmp/check.log"; bad=1
  fi
done
[ -s "$tmp/PROVENANCE.txt" ] || { echo "no PROVENANCE.txt written"; bad=1; }
[ $bad -eq 0 ] && echo "update-goldens.sh remade $made goldens, each matching its golden"
exit $bad
