#!/usr/bin/env bash
# Every exercise of an exercise file through the real grader:
#   test_exercise_cli.sh RENDER EXERCISES.ini
# For exercise N (its id and answer read from the file), states are written
# with shading-render --save-state: the default state, the exercise's start
# (--exercise FILE --step N) and its target (the start with --keys ANSWER).
# Then shading-render --exercise FILE --check STATE --step N must exit 0
# with "exercise=ID ... pass=yes" for the target, and 1 with "pass=no
# reason=..." for the default state and for the start.  The start and the target name
# exercise N ([view] exercise = ID): without --step only N is graded,
# "... named_by=state", the target passing (0) and the start not (1); the
# default state names none and passes none (1, a pass=no line per
# exercise).  A state naming an id the file lacks exits 2 with one line.
# The states go into a fresh temporary directory, removed when every check
# passes and kept (its path printed) when one fails.
set -u
render=$1 file=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/exercise-cli.XXXXXX") || exit 1
fail=0
bad() { echo "FAIL $*"; fail=1; }

# "N<TAB>id<TAB>answer" for each [exercise], in order (the starter set
# writes "key = value" with no comment after an id or an answer).
list=$(awk '
  /^[ \t]*\[exercise\][ \t]*$/ { n++ }
  n && /^[ \t]*id[ \t]*=/     { sub(/^[^=]*=[ \t]*/, ""); id[n] = $0 }
  n && /^[ \t]*answer[ \t]*=/ { sub(/^[^=]*=[ \t]*/, ""); ans[n] = $0 }
  END { for (i = 1; i <= n; i++) printf "%d\t%s\t%s\n", i, id[i], ans[i] }' "$file")
count=$(grep -c . <<<"$list")
[ "$count" -ge 1 ] || { echo "FAIL no [exercise] in $file"; exit 1; }

"$render" --save-state "$out/default.ini" || { echo "FAIL --save-state of the default state"; exit 1; }

# check STATE STEP WANT_EXIT WANT_PASS ID
check() {
  local state=$1 step=$2 want=$3 pass=$4 id=$5 got rc
  got=$("$render" --exercise "$file" --check "$state" --step "$step" 2>&1)
  rc=$?
  echo "  $(basename "$state") --step $step: exit $rc: $got"
  [ "$rc" -eq "$want" ] || bad "$id: $(basename "$state") exits $rc, expected $want"
  [ "$(grep -c . <<<"$got")" -eq 1 ] || bad "$id: expected one line, got: $got"
  # A state that does not pass is told why, last on its line.
  local tail=""
  [ "$pass" = no ] && tail=" reason=?*"
  [[ $got == exercise=$id\ rmse=*\ max=*\ pass=$pass$tail ]] ||
    bad "$id: expected 'exercise=$id rmse=... max=... pass=$pass${tail:+ reason=...}', got '$got'"
}

while IFS=$'\t' read -r n id answer; do
  [ -n "$id" ] && [ -n "$answer" ] || { bad "exercise $n: no id or answer read"; continue; }
  echo "exercise $n: $id (answer '$answer')"
  "$render" --exercise "$file" --step "$n" --save-state "$out/$id-start.ini" ||
    { bad "$id: --save-state of the start"; continue; }
  "$render" --exercise "$file" --step "$n" --keys "$answer" --save-state "$out/$id-target.ini" ||
    { bad "$id: --save-state of the target"; continue; }
  check "$out/$id-target.ini" "$n" 0 yes "$id"
  check "$out/default.ini" "$n" 1 no "$id"
  check "$out/$id-start.ini" "$n" 1 no "$id"
  # The states name their exercise ([view] exercise = ID): without
  # --step that one alone is graded, and the line says so.
  grep -qx "exercise = $id" "$out/$id-target.ini" || bad "$id: the saved target names no exercise"
  "$render" --exercise "$file" --check "$out/$id-target.ini" >"$out/$id-all.txt" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || bad "$id: the target without --step exits $rc, expected 0"
  [ "$(grep -c . "$out/$id-all.txt")" -eq 1 ] &&
    grep -qx "exercise=$id rmse=.* max=.* pass=yes named_by=state" "$out/$id-all.txt" ||
    bad "$id: the target without --step: expected its own line alone, pass=yes named_by=state: $(cat "$out/$id-all.txt")"
  "$render" --exercise "$file" --check "$out/$id-start.ini" >"$out/$id-start.txt" 2>&1
  rc=$?
  [ "$rc" -eq 1 ] || bad "$id: the start without --step exits $rc, expected 1"
  [ "$(grep -c . "$out/$id-start.txt")" -eq 1 ] &&
    grep -qx "exercise=$id rmse=.* max=.* pass=no named_by=state reason=..*" "$out/$id-start.txt" ||
    bad "$id: the start without --step: expected its own line alone, pass=no named_by=state: $(cat "$out/$id-start.txt")"
done <<<"$list"

# A state that answers exercise 2 passes its own exercise only: named, it
# is not graded against the others (it would pass none of them either way
# but its own); with --step 1 the named exercise gives way.
first=$(sed -n '1s/^[0-9]*\t\([^\t]*\)\t.*/\1/p' <<<"$list")
second=$(sed -n '2s/^[0-9]*\t\([^\t]*\)\t.*/\1/p' <<<"$list")
if [ -n "$second" ]; then
  got=$("$render" --exercise "$file" --check "$out/$second-target.ini" --step 1 2>&1)
  rc=$?
  [ "$rc" -eq 1 ] && [[ $got == "exercise=$first rmse="*" pass=no reason="?* ]] ||
    bad "--step 1 on $second's target: exit $rc, '$got' (expected exercise $first, pass=no, exit 1)"
fi

# A state naming an id the file lacks is bad input: exit 2, one line
# naming the id and the file's ids, nothing on standard output.
sed 's/^exercise = .*/exercise = no-such-exercise/' "$out/$first-target.ini" >"$out/unknown.ini"
"$render" --exercise "$file" --check "$out/unknown.ini" >"$out/unknown.out" 2>"$out/unknown.err"
rc=$?
[ "$rc" -eq 2 ] || bad "a state naming an unknown exercise exits $rc, expected 2"
[ ! -s "$out/unknown.out" ] || bad "a state naming an unknown exercise printed: $(cat "$out/unknown.out")"
[ "$(grep -c . "$out/unknown.err")" -eq 1 ] &&
  grep -q "exercise = 'no-such-exercise' is not an exercise of '.*': expected one of $first, " "$out/unknown.err" ||
  bad "the unknown exercise's message: $(cat "$out/unknown.err")"
# A malformed id is refused as the state file is read, with its line.
sed 's/^exercise = .*/exercise = Not An Id/' "$out/$first-target.ini" >"$out/malformed.ini"
"$render" --exercise "$file" --check "$out/malformed.ini" >/dev/null 2>"$out/malformed.err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "malformed.ini:[0-9]*: \[view\] key 'exercise' = 'Not An Id'" "$out/malformed.err" ||
  bad "a malformed exercise id: exit $rc, $(cat "$out/malformed.err")"

"$render" --exercise "$file" --check "$out/default.ini" >"$out/default-all.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] || bad "the default state without --step exits $rc, expected 1"
[ "$(grep -c ' pass=no reason=..*$' "$out/default-all.txt")" -eq "$count" ] ||
  bad "the default state without --step: expected $count pass=no lines: $(cat "$out/default-all.txt")"
if [ $fail -eq 0 ]; then
  rm -rf "$out"
  echo "ok: $count exercises, each target passes, the default and the start fail"
else
  echo "the states are in $out"
fi
exit $fail
