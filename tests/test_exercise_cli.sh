#!/usr/bin/env bash
# Every exercise of an exercise file through the real grader:
#   test_exercise_cli.sh RENDER EXERCISES.ini
# For exercise N (its id and answer read from the file), states are written
# with shading-render --save-state: the default state, the exercise's start
# (--exercise FILE --step N) and its target (the start with --keys ANSWER).
# Then shading-render --exercise FILE --check STATE --step N must exit 0
# with "exercise=ID ... pass=yes" for the target, and 1 with pass=no for
# the default state and for the start; without --step the target passes
# (0) and the default state passes none (1, a pass=no line per exercise).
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
  [[ $got == "exercise=$id rmse="*" max="*" pass=$pass" ]] ||
    bad "$id: expected 'exercise=$id rmse=... max=... pass=$pass', got '$got'"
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
  # Without --step: the target passes (its own exercise at least).
  "$render" --exercise "$file" --check "$out/$id-target.ini" >"$out/$id-all.txt" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || bad "$id: the target without --step exits $rc, expected 0"
  grep -qx "exercise=$id rmse=.* max=.* pass=yes" "$out/$id-all.txt" ||
    bad "$id: the target's own line without --step is not pass=yes"
done <<<"$list"

"$render" --exercise "$file" --check "$out/default.ini" >"$out/default-all.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] || bad "the default state without --step exits $rc, expected 1"
[ "$(grep -c 'pass=no$' "$out/default-all.txt")" -eq "$count" ] ||
  bad "the default state without --step: expected $count pass=no lines: $(cat "$out/default-all.txt")"
if [ $fail -eq 0 ]; then
  rm -rf "$out"
  echo "ok: $count exercises, each target passes, the default and the start fail"
else
  echo "the states are in $out"
fi
exit $fail
