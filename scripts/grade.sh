#!/usr/bin/env bash
# Grades a directory of students' saved states against an exercise file,
# for an instructor's CI (docs/exercises.md, "Grading a class"):
#
#   scripts/grade.sh EXERCISES.ini DIR [N|ID] [--csv FILE] [--json FILE]
#
# Every DIR/*.ini is a state a student saved (s in shading-lab, or
# shading-render --save-state).  Each is graded by shading-render
# --exercise EXERCISES.ini --check STATE.ini, the states in parallel (one
# job per core: nproc, or $GRADE_JOBS): against exercise N when N is given
# (a number, or an exercise's id); else against the exercise the state
# names; else, for a state that names none, against every exercise, when
# passing any one of them is enough.  A state that cannot be graded (not
# a text file, too large, NaN, a size past the limits, an id the file
# lacks, over $GRADE_TIMEOUT seconds: 120) gets its row with the reason,
# and the others are graded.
#
# Prints one row per state -- the verdict, the exercise it passed (or came
# closest to) and its figures -- then a count; writes the rows as CSV
# (state,exercise,pass,rmse,max,reason; --csv, default grades.csv) and
# Gradescope's autograder results.json (--json, default results.json: a
# test per exercise of the file, score 1 when a state of DIR passes it,
# its output the reason).  A default file that exists is not replaced:
# name it to replace it.  Exit 0 when every state passes (a GitHub
# Classroom step runs this as it is), 1 when one does not or cannot be
# graded, 2 for bad usage.  $SHADING_RENDER names the program; else
# shading-render on the PATH, else the tree's build/shading-render.
set -u
usage() {
  echo "usage: scripts/grade.sh EXERCISES.ini DIR [N|ID] [--csv FILE] [--json FILE]" >&2
  exit 2
}
args=() csv= json=
while [ $# -gt 0 ]; do
  case $1 in
  --csv) [ $# -ge 2 ] && [ -n "$2" ] || usage; csv=$2; shift 2 ;;
  --json) [ $# -ge 2 ] && [ -n "$2" ] || usage; json=$2; shift 2 ;;
  --*) echo "grade.sh: unknown option '$1'" >&2; usage ;;
  *) args+=("$1"); shift ;;
  esac
done
[ ${#args[@]} -eq 2 ] || [ ${#args[@]} -eq 3 ] || usage
file=${args[0]} dir=${args[1]} which=${args[2]:-}
[ -f "$file" ] || { echo "grade.sh: no exercise file '$file'" >&2; exit 2; }
[ -d "$dir" ] || { echo "grade.sh: no directory '$dir'" >&2; exit 2; }
while [ "$dir" != / ] && [ "${dir%/}" != "$dir" ]; do dir=${dir%/}; done
for pair in "csv:grades.csv" "json:results.json"; do
  var=${pair%%:*} def=${pair#*:}
  if [ -z "${!var}" ]; then
    [ -e "$def" ] && { echo "grade.sh: '$def' exists: expected --$var $def to replace it, or another name" >&2; exit 2; }
    printf -v "$var" '%s' "$def"
  fi
  [ -d "${!var}" ] && { echo "grade.sh: --$var '${!var}' is a directory: expected a file" >&2; exit 2; }
  [ -d "$(dirname -- "${!var}")" ] || { echo "grade.sh: --$var '${!var}': no directory '$(dirname -- "${!var}")'" >&2; exit 2; }
done

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
render=${SHADING_RENDER:-}
if [ -z "$render" ]; then
  render=$(command -v shading-render || true)
  [ -n "$render" ] || render=$here/build/shading-render
fi
[ -x "$render" ] || { echo "grade.sh: no shading-render at '$render' (set SHADING_RENDER)" >&2; exit 2; }
jobs=${GRADE_JOBS:-$(nproc 2>/dev/null || echo 2)}
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "grade.sh: GRADE_JOBS='$jobs': expected a positive integer" >&2; exit 2; }
limit=${GRADE_TIMEOUT:-120}
[[ $limit =~ ^[1-9][0-9]*$ ]] || { echo "grade.sh: GRADE_TIMEOUT='$limit': expected seconds, a positive integer" >&2; exit 2; }

T=$(mktemp -d "${TMPDIR:-/tmp}/grade.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT

# The file's ids in order (--check's lines for the default state name
# every exercise); an id given as N|ID becomes its number.
"$render" --save-state "$T/default.ini" &&
  ids=$("$render" --exercise "$file" --check "$T/default.ini" 2>"$T/ids.err" |
        sed -n 's/^exercise=\([^ ]*\) .*/\1/p')
[ -n "${ids:-}" ] || { echo "grade.sh: $(tail -n 1 "$T/ids.err")" >&2; exit 2; }
step=()
if [ -n "$which" ]; then
  if [[ $which =~ ^[0-9]+$ ]]; then
    step=(--step "$which")
  else
    n=$(grep -nxF -- "$which" <<<"$ids" | cut -d: -f1)
    [ -n "$n" ] || { echo "grade.sh: '$file' has no exercise '$which'" >&2; exit 2; }
    step=(--step "$n")
  fi
fi

shopt -s nullglob
states=("$dir"/*.ini)
[ ${#states[@]} -gt 0 ] || { echo "grade.sh: no .ini files in '$dir'" >&2; exit 2; }

# One state: its row (state, exercise, verdict, rmse, max, reason, parted
# by the byte 037, which no field holds), into $T/rows/INDEX.  verdict is pass, FAIL or BAD (not graded).
grade_one() {
  local i=${1%%:*} s=${1#*:} out rc best id rmse max reason verdict name
  name=$(basename -- "$s")
  name=${name//[$'\t\r\n\037']/ }
  # results.json must be UTF-8 (Gradescope reads it as JSON): a name that
  # is not keeps its valid bytes and says so.
  local text
  if command -v iconv >/dev/null; then
    text=$(printf '%s' "$name" | iconv -f UTF-8 -t UTF-8 -c 2>/dev/null)
    [ "$text" = "$name" ] || name="$text (the file's name is not UTF-8)"
  fi

  out=$(timeout "$limit" "$render" --exercise "$file" --check "$s" "${step[@]}" 2>&1)
  rc=$?
  best= id= rmse= max= reason=
  if [ $rc -eq 0 ] || [ $rc -eq 1 ]; then
    # The passing line, else the closest (the smallest RMSE).
    best=$(grep '^exercise=' <<<"$out" | grep -E ' pass=yes( |$)' | head -n 1)
    [ -n "$best" ] || best=$(grep '^exercise=' <<<"$out" | sort -t= -k3 -g | head -n 1)
    id=$(sed -n 's/^exercise=\([^ ]*\) .*/\1/p' <<<"$best")
    rmse=$(sed -n 's/.* rmse=\([^ ]*\) .*/\1/p' <<<"$best")
    max=$(sed -n 's/.* max=\([^ ]*\) .*/\1/p' <<<"$best")
    reason=$(sed -n 's/.* reason=//p' <<<"$best")
  fi
  if [ $rc -eq 0 ] && [ -n "$best" ]; then
    verdict=pass
  elif [ $rc -eq 1 ] && [ -n "$best" ]; then
    verdict=FAIL
  else
    verdict=BAD
    if [ $rc -eq 124 ]; then
      reason="grading took over $limit s"
    else
      reason=$(tail -n 1 <<<"$out" | sed 's/^shading-render: //')
      [ -n "$reason" ] || reason="shading-render exited with $rc"
    fi
    # The exercise the state names, when its [view] is readable.
    id=$(LC_ALL=C grep -a -m 1 -E '^[ \t]*exercise[ \t]*=' -- "$s" 2>/dev/null |
         sed 's/^[^=]*=[ \t]*//; s/[^a-z0-9_-].*//' | cut -c1-32)
  fi
  printf '%s\037%s\037%s\037%s\037%s\037%s\n' "$name" "$id" "$verdict" "$rmse" "$max" \
    "${reason//[$'\t\r\n\037']/ }" >"$T/rows/$i"
}
export -f grade_one
export file render limit T
export GRADE_STEP="${step[*]}"
# step=() is an array, which export cannot carry: the workers rebuild it.
mkdir "$T/rows"
for i in "${!states[@]}"; do printf '%d:%s\0' "$i" "${states[$i]}"; done |
  xargs -0 -P "$jobs" -I{} bash -c 'step=($GRADE_STEP); grade_one "$1"' _ {}

printf '%-28s %-6s %-20s %9s %5s\n' state result exercise rmse max
passed=0 failed=0
: >"$T/rows.tsv"
for i in "${!states[@]}"; do
  if [ ! -s "$T/rows/$i" ]; then # the worker itself failed
    printf '%s\037\037BAD\037\037\037not graded\n' "$(basename -- "${states[$i]}")" >"$T/rows/$i"
  fi
  IFS=$'\037' read -r name id verdict rmse max reason <"$T/rows/$i"
  cat "$T/rows/$i" >>"$T/rows.tsv"
  if [ "$verdict" = BAD ]; then
    printf '%-28s %-6s %s\n' "$name" BAD "$reason"
  else
    printf '%-28s %-6s %-20s %9s %5s\n' "$name" "$verdict" "$id" "$rmse" "$max"
  fi
  if [ "$verdict" = pass ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
done
echo "$passed passed, $failed failed of ${#states[@]}"

# The CSV: every field quoted where it holds a comma, a quote or a space,
# and a text a spreadsheet would take for a formula (= + - @ first: a file
# named =HYPERLINK(...).ini) led by a quote mark, which shows it as text.
awk -F'\037' 'function q(s) { if (s ~ /^[=+@-]/) s = "\047" s
  if (s ~ /[",]/ || s ~ / /) { gsub(/"/, "\"\"", s); return "\"" s "\"" } return s }
  BEGIN { print "state,exercise,pass,rmse,max,reason" }
  { print q($1) "," q($2) "," ($3 == "pass" ? "yes" : "no") "," $4 "," $5 "," q($6) }' \
  "$T/rows.tsv" >"$T/grades.csv" && mv -f "$T/grades.csv" "$csv" ||
  { echo "grade.sh: cannot write '$csv'" >&2; exit 2; }

# Gradescope's results.json: a test per exercise (or the one asked for),
# passed when a state of the folder passes it.
first=1 wanted=$ids
if [ ${#step[@]} -gt 0 ]; then
  first=${step[1]}
  wanted=$(sed -n "${first}p" <<<"$ids")
fi
awk -F'\037' -v ids="$wanted" -v first="$first" '
  function j(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s); gsub(/[\001-\037]/, " ", s); return "\"" s "\"" }
  { if ($3 == "pass" && !($2 in ok)) ok[$2] = $1 " passes (rmse " $4 ", max " $5 ")"
    else if ($3 != "pass" && !($2 in why)) why[$2] = $1 ": " $6 }
  END {
    n = split(ids, list, "\n"); total = 0
    printf "{\n  \"tests\": [\n"
    for (k = 1; k <= n; k++) {
      id = list[k]; score = (id in ok) ? 1 : 0; total += score
      out = (id in ok) ? ok[id] : (id in why) ? why[id] : "no state of the folder answers this exercise"
      printf "    {\"name\": %s, \"score\": %d, \"max_score\": 1, \"output\": %s}%s\n", j("exercise " (first + k - 1) ": " id), score, j(out), k < n ? "," : ""
    }
    printf "  ],\n  \"score\": %d\n}\n", total
  }' "$T/rows.tsv" >"$T/results.json" && mv -f "$T/results.json" "$json" ||
  { echo "grade.sh: cannot write '$json'" >&2; exit 2; }
[ $failed -eq 0 ]
