#!/usr/bin/env bash
# scripts/grade.sh, the README's grading example, on a class of three:
#   test_grade_script.sh RENDER SOURCE_DIR
# alice saved exercise 1's target, bob the default state, dave a broken
# file.  The table must say pass / FAIL / BAD and the script exit 1; with
# alice alone it exits 0; naming an exercise by id grades only that one.
set -u
render=$1 src=$2
file=$src/exercises/lecture10.ini grade=$src/scripts/grade.sh
T=$(mktemp -d "${TMPDIR:-/tmp}/grade-test.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL $*"; exit 1; }
export SHADING_RENDER=$render
mkdir "$T/class" "$T/one"
"$render" --exercise "$file" --step 1 --keys w --save-state "$T/class/alice.ini" || fail "alice"
"$render" --save-state "$T/class/bob.ini" || fail "bob"
printf '[view]\nmode = gouraud\n' >"$T/class/dave.ini"
cp "$T/class/alice.ini" "$T/one/"

out=$("$grade" "$file" "$T/class"); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "a class with a failing state exits $rc, expected 1"
grep -Eq '^alice\.ini +pass +w-directional +0\.0000 +0$' <<<"$out" || fail "alice's row"
grep -Eq '^bob\.ini +FAIL ' <<<"$out" || fail "bob's row"
grep -Eq "^dave\.ini +BAD .*dave\.ini:2: \[view\] key 'mode' = 'gouraud'" <<<"$out" || fail "dave's row"
grep -qx '1 passed, 2 failed of 3' <<<"$out" || fail "the count"

out=$("$grade" "$file" "$T/one"); rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "a passing class exits $rc, expected 0"

# By id: alice's state answers exercise 1, not the depth exercise.
out=$("$grade" "$file" "$T/one" gouraud-depth); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "alice against gouraud-depth exits $rc, expected 1"
grep -Eq '^alice\.ini +FAIL +gouraud-depth ' <<<"$out" || fail "the row names gouraud-depth"
out=$("$grade" "$file" "$T/one" 1); rc=$?
[ $rc -eq 0 ] || fail "alice against exercise 1 exits $rc, expected 0"
"$grade" "$file" "$T/one" no-such-id 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "an unknown id exits $rc, expected 2"
"$grade" "$file" 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "bad usage exits $rc, expected 2"
echo "ok: grade.sh grades a class"
