#!/usr/bin/env bash
# Grades a directory of students' saved states against an exercise file,
# for an instructor's CI (README "For instructors: exercises"):
#
#   scripts/grade.sh EXERCISES.ini DIR [N]
#
# Every DIR/*.ini is a state a student saved (s in shading-lab, or
# shading-render --save-state).  Each is graded by shading-render
# --exercise EXERCISES.ini --check STATE.ini: against exercise N when N is
# given (a number, or an exercise's id); else against the exercise the
# state names (a state saved during an exercise holds "exercise = ID" in
# its [view]; an id the file lacks makes a BAD row); else, for a state
# that names none, against every exercise, when passing any one of them
# is enough.  Prints one row per state -- the
# verdict, the exercise it passed (or came closest to) and its figures --
# then a count.  Exit 0 when every state passes, 1 when one does not (or
# cannot be graded: a bad state file is a failed row, with its message),
# 2 for bad usage.  $SHADING_RENDER names the program; else shading-render
# on the PATH, else the tree's build/shading-render.
set -u
usage() { echo "usage: scripts/grade.sh EXERCISES.ini DIR [N|ID]" >&2; exit 2; }
[ $# -eq 2 ] || [ $# -eq 3 ] || usage
file=$1 dir=$2 which=${3:-}
[ -f "$file" ] || { echo "grade.sh: no exercise file '$file'" >&2; exit 2; }
[ -d "$dir" ] || { echo "grade.sh: no directory '$dir'" >&2; exit 2; }

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
render=${SHADING_RENDER:-}
if [ -z "$render" ]; then
  render=$(command -v shading-render || true)
  [ -n "$render" ] || render=$here/build/shading-render
fi
[ -x "$render" ] || { echo "grade.sh: no shading-render at '$render' (set SHADING_RENDER)" >&2; exit 2; }

# An id is turned into its number with the file's own list (--check's
# "exercise=ID" lines of the default state name every exercise in order).
step=()
if [ -n "$which" ]; then
  if [[ $which =~ ^[0-9]+$ ]]; then
    step=(--step "$which")
  else
    t=$(mktemp -d "${TMPDIR:-/tmp}/grade.XXXXXX")
    "$render" --save-state "$t/default.ini" &&
      ids=$("$render" --exercise "$file" --check "$t/default.ini" |
            sed -n 's/^exercise=\([^ ]*\) .*/\1/p')
    rm -rf "$t"
    n=$(grep -nxF -- "$which" <<<"$ids" | cut -d: -f1)
    [ -n "$n" ] || { echo "grade.sh: '$file' has no exercise '$which'" >&2; exit 2; }
    step=(--step "$n")
  fi
fi

shopt -s nullglob
states=("$dir"/*.ini)
[ ${#states[@]} -gt 0 ] || { echo "grade.sh: no .ini files in '$dir'" >&2; exit 2; }

printf '%-28s %-6s %-20s %9s %5s\n' state result exercise rmse max
passed=0 failed=0
for s in "${states[@]}"; do
  out=$("$render" --exercise "$file" --check "$s" "${step[@]}" 2>&1)
  rc=$?
  name=$(basename "$s")
  if [ $rc -eq 0 ] || [ $rc -eq 1 ]; then
    # The passing line, else the closest (the smallest RMSE); a line may
    # end in " named_by=state".
    best=$(grep '^exercise=' <<<"$out" | grep -E ' pass=yes( |$)' | head -n 1)
    [ -n "$best" ] || best=$(grep '^exercise=' <<<"$out" |
                             sort -t= -k3 -g | head -n 1)
    id=$(sed -n 's/^exercise=\([^ ]*\) .*/\1/p' <<<"$best")
    rmse=$(sed -n 's/.* rmse=\([^ ]*\) .*/\1/p' <<<"$best")
    max=$(sed -n 's/.* max=\([^ ]*\) .*/\1/p' <<<"$best")
  fi
  if [ $rc -eq 0 ]; then
    printf '%-28s %-6s %-20s %9s %5s\n' "$name" pass "$id" "$rmse" "$max"
    passed=$((passed + 1))
  elif [ $rc -eq 1 ] && [ -n "${best:-}" ]; then
    printf '%-28s %-6s %-20s %9s %5s\n' "$name" FAIL "$id" "$rmse" "$max"
    failed=$((failed + 1))
  else
    printf '%-28s %-6s %s\n' "$name" BAD "$(tail -n 1 <<<"$out")"
    failed=$((failed + 1))
  fi
done
echo "$passed passed, $failed failed of ${#states[@]}"
[ $failed -eq 0 ]
