#!/usr/bin/env bash
# The time scripts/grade.sh takes per state, on a class of 200 states
# against the starter set (a benchmark run that prints figures, not a
# timed test):
#   scripts/grade-bench.sh [RENDER]
# The class: for each exercise of exercises/lecture10.ini its start, its
# target and a near miss (the answer's keys one short), cycled to 200
# states, every tenth one naming no exercise (graded against all eleven).
# Prints the states, the jobs, the seconds and the seconds per state.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
render=${1:-$here/build/shading-render}
file=$here/exercises/lecture10.ini
count=${GRADE_BENCH_STATES:-200}
T=$(mktemp -d "${TMPDIR:-/tmp}/grade-bench.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
mkdir "$T/class" "$T/made"
list=$(awk '/^\[exercise\]/ { n++ } n && /^answer[ \t]*=/ { sub(/^[^=]*=[ \t]*/, ""); print n "\t" $0 }' "$file")
k=0
while IFS=$'\t' read -r n answer; do
  "$render" --exercise "$file" --step "$n" --save-state "$T/made/$n-start.ini" &&
  "$render" --exercise "$file" --step "$n" --keys "$answer" --save-state "$T/made/$n-target.ini" || exit 1
  if [ ${#answer} -gt 1 ]; then
    "$render" --exercise "$file" --step "$n" --keys "${answer%?}" --save-state "$T/made/$n-near.ini" || exit 1
  fi
done <<<"$list"
"$render" --save-state "$T/made/unnamed.ini" || exit 1
made=("$T"/made/*.ini)
for i in $(seq 0 $((count - 1))); do
  if [ $((i % 10)) -eq 9 ]; then src=$T/made/unnamed.ini; else src=${made[$((i % ${#made[@]}))]}; fi
  cp "$src" "$T/class/$(printf 's%03d' "$i").ini"
done
jobs=${GRADE_JOBS:-$(nproc)}
load=$(cut -d' ' -f1 /proc/loadavg)
t0=$(date +%s.%N)
SHADING_RENDER=$render GRADE_JOBS=$jobs "$here/scripts/grade.sh" "$file" "$T/class" \
  --csv "$T/grades.csv" --json "$T/results.json" >"$T/table.txt"
rc=$?
t1=$(date +%s.%N)
tail -n 1 "$T/table.txt"
awk -v a="$t0" -v b="$t1" -v n="$count" -v j="$jobs" -v rc="$rc" -v load="$load" \
  'BEGIN { printf "states=%d jobs=%d exit=%d seconds=%.1f per_state_ms=%.0f load_before=%s\n", n, j, rc, b - a, 1000 * (b - a) / n, load }'
