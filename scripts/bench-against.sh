#!/usr/bin/env bash
# One view's frame time, this tree against another revision, in turns:
#
#   scripts/bench-against.sh [--pairs N] REV MEASURE...
#   scripts/bench-against.sh [--pairs N] --old OLD_BENCH --new NEW_BENCH MEASURE...
#
# MEASURE is what shading-bench --measure times alone and prints as
# "... N ms per frame, ..." (d4@1280x960, reference@600x600:highlight,
# error@1280x960:highlight; docs/bench.md).  The first form builds REV's
# shading-bench from `git archive` in a temporary directory (removed at
# the end) and this tree's with scripts/setup.sh; the second takes two
# built benches.  Each MEASURE runs N times (default 5) on each, in
# pairs whose order alternates (old new, new old, ...) so that a drift of
# the machine's speed falls on both alike.  Printed: every pair's two
# frame times and new/old, then the median and the range of the ratios.
# This machine's speed moves by up to 2x between runs and 20-30% between
# seconds: only the ratio within a pair means anything, and a median
# inside the range's noise is no change.
#
# Exit 0; 1 when a bench fails or prints no frame time; 2 for bad
# arguments, naming them.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage="usage: bench-against.sh [--pairs N] REV MEASURE... | [--pairs N] --old BENCH --new BENCH MEASURE..."
die2() { echo "bench-against.sh: $*" >&2; exit 2; }

pairs=5 old="" new="" rev="" measures=()
while [ $# -gt 0 ]; do
  case "$1" in
    --pairs)
      [ $# -ge 2 ] || die2 "--pairs needs a count"
      [[ "$2" =~ ^[1-9][0-9]?$ ]] || die2 "--pairs '$2': expected a count from 1 to 99"
      pairs=$2; shift 2 ;;
    --old) [ $# -ge 2 ] || die2 "--old needs a bench"; old=$2; shift 2 ;;
    --new) [ $# -ge 2 ] || die2 "--new needs a bench"; new=$2; shift 2 ;;
    -*) die2 "unknown option '$1': $usage" ;;
    *)
      if [ -z "$old" ] && [ -z "$rev" ]; then rev=$1; else measures+=("$1"); fi
      shift ;;
  esac
done
if [ -n "$old" ] || [ -n "$new" ]; then
  [ -n "$old" ] && [ -n "$new" ] || die2 "--old and --new go together: $usage"
  [ -n "$rev" ] && { measures=("$rev" "${measures[@]}"); rev=""; }
  for b in "$old" "$new"; do [ -x "$b" ] || die2 "'$b' is not an executable bench"; done
else
  [ -n "$rev" ] || die2 "no revision: $usage"
fi
[ ${#measures[@]} -gt 0 ] || die2 "no MEASURE: $usage"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench-against.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
if [ -n "$rev" ]; then
  git -C "$here" rev-parse --verify --quiet "$rev^{commit}" >/dev/null ||
    die2 "'$rev' is no revision of $here"
  "$here/scripts/setup.sh" >/dev/null
  new=${BUILD_DIR:-$here/build}/shading-bench
  echo "bench-against.sh: building $rev's shading-bench in $tmp" >&2
  mkdir "$tmp/src"
  git -C "$here" archive "$rev" | tar -x -C "$tmp/src"
  cmake -S "$tmp/src" -B "$tmp/build" -DCMAKE_BUILD_TYPE=Release >"$tmp/build.log" 2>&1 &&
    cmake --build "$tmp/build" --target shading-bench -j"$(nproc)" >>"$tmp/build.log" 2>&1 ||
    { tail -n 20 "$tmp/build.log" >&2; echo "bench-against.sh: $rev did not build" >&2; exit 1; }
  old=$tmp/build/shading-bench
fi

# One run of bench for measure: its frame time in ms, on stdout.
frame_ms() {
  local out ms
  out=$("$1" --measure "$2" 2>&1) || { printf '%s\n' "$out" | tail -n 3 >&2; return 1; }
  ms=$(printf '%s\n' "$out" | sed -n 's/.*: \([0-9][0-9.]*\) ms per frame.*/\1/p' | tail -n 1)
  [ -n "$ms" ] || { echo "bench-against.sh: '$1 --measure $2' printed no 'ms per frame': expected a single view such as error@1280x960:highlight" >&2; return 1; }
  printf '%s\n' "$ms"
}

echo "# new: $new"
echo "# old: $old${rev:+ ($rev)}"
echo "# load average at the start: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)"
for m in "${measures[@]}"; do
  ratios=()
  for i in $(seq 1 "$pairs"); do
    if [ $((i % 2)) -eq 1 ]; then
      o=$(frame_ms "$old" "$m") || exit 1
      n=$(frame_ms "$new" "$m") || exit 1
    else
      n=$(frame_ms "$new" "$m") || exit 1
      o=$(frame_ms "$old" "$m") || exit 1
    fi
    r=$(awk -v n="$n" -v o="$o" 'BEGIN { printf "%.3f", (o > 0) ? n / o : 0 }')
    ratios+=("$r")
    echo "$m pair $i: old $o ms, new $n ms, new/old $r"
  done
  printf '%s\n' "${ratios[@]}" | sort -g | awk -v m="$m" '
    { r[NR] = $1 }
    END {
      med = (NR % 2) ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
      printf "%s: new/old median %.3f, range %.3f-%.3f over %d pairs\n", m, med, r[1], r[NR], NR
    }'
done
