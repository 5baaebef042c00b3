#!/usr/bin/env bash
# scripts/grade.sh, the README's grading example, on a class of three:
#   test_grade_script.sh RENDER SOURCE_DIR
# alice saved exercise 1's target, bob the default state, dave a broken
# file, and six hostile states (binary, 10 MB, NaN, 1e30, a size past the
# limits, another exercise's id): the table must say pass / FAIL / BAD,
# the CSV and results.json hold a row and a test each, and the script
# exit 1; with alice alone it exits 0; naming an exercise by id grades
# only that one.  Everything is written inside the test's directory.
set -u
render=$1 src=$2
file=$src/exercises/lecture10.ini grade=$src/scripts/grade.sh
T=$(mktemp -d "${TMPDIR:-/tmp}/grade-test.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL $*"; exit 1; }
export SHADING_RENDER=$render
mkdir "$T/class" "$T/one"
cd "$T" || fail "cd"
"$render" --exercise "$file" --step 1 --keys w --save-state "$T/class/alice.ini" || fail "alice"
"$render" --save-state "$T/class/bob.ini" || fail "bob"
printf '[view]\nmode = gouraud\n' >"$T/class/dave.ini"
cp "$T/class/alice.ini" "$T/one/"
# The hostile states, made from alice's.
a=$T/class/alice.ini
head -c 4096 /dev/urandom | tr -d '\n' >"$T/class/h-binary.ini"
{ cat "$a"; head -c 10000000 /dev/zero | tr '\0' ';'; } >"$T/class/h-big.ini"
sed '0,/^position = /s/^position = .*/position = nan 1 1 0/' "$a" >"$T/class/h-nan.ini"
sed '0,/^position = /s/^position = .*/position = 1e30 1 1 0/' "$a" >"$T/class/h-huge.ini"
sed 's/^size = .*/size = 100000 100000/' "$a" >"$T/class/h-size.ini"
sed 's/^exercise = .*/exercise = highlight/' "$a" >"$T/class/h-other.ini"
grep -q 'position = nan' "$T/class/h-nan.ini" && grep -q 'position = 1e30' "$T/class/h-huge.ini" ||
  fail "the hostile states were not made"

out=$("$grade" "$file" "$T/class"); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "a class with a failing state exits $rc, expected 1"
grep -Eq '^alice\.ini +pass +w-directional +0\.0000 +0$' <<<"$out" || fail "alice's row"
grep -Eq '^bob\.ini +FAIL ' <<<"$out" || fail "bob's row"
grep -Eq "^dave\.ini +BAD .*dave\.ini:2: \[view\] key 'mode' = 'gouraud'" <<<"$out" || fail "dave's row"
grep -qx '1 passed, 8 failed of 9' <<<"$out" || fail "the count"
# The CSV: a header and a row per state, each with its reason.
csv=$T/grades.csv
[ "$(wc -l <"$csv")" -eq 10 ] || fail "grades.csv has $(wc -l <"$csv") lines, expected 10: $(cat "$csv")"
head -n 1 "$csv" | grep -qx 'state,exercise,pass,rmse,max,reason' || fail "the CSV's header"
grep -qx 'alice.ini,w-directional,yes,0.0000,0,' "$csv" || fail "alice's CSV row"
grep -Eq '^bob\.ini,[a-z0-9-]+,no,[0-9.]+,[0-9]+,"locked in this exercise: ' "$csv" || fail "bob's CSV row"
grep -Eq "^h-binary\.ini,,no,,,\".*this is not a text file" "$csv" || fail "the binary state's row"
grep -Eq "^h-big\.ini,w-directional,no,,,\".*is over 1048576 bytes" "$csv" || fail "the 10 MB state's row"
grep -Eq "^h-nan\.ini,w-directional,no,,,\".*'nan' is not finite" "$csv" || fail "the NaN state's row"
grep -Eq '^h-huge\.ini,w-directional,no,[0-9.]+,[0-9]+,"locked in this exercise: light0.position.x is 1e\+30, the start has -1"$' "$csv" ||
  fail "the 1e30 state's row"
grep -Eq "^h-size\.ini,w-directional,no,,,\".*key 'size' = '100000 100000'" "$csv" || fail "the size state's row"
grep -Eq '^h-other\.ini,highlight,no,[0-9.]+,[0-9]+,"locked in this exercise: ' "$csv" || fail "another id's row"
# results.json: a test per exercise, alice's passed.
json=$T/results.json
# As many as the file has: counted from it, not a number written in.
count=$(grep -c '^\[exercise\]' "$file")
[ "$(grep -c '"max_score": 1' "$json")" -eq "$count" ] || fail "results.json: expected $count tests: $(cat "$json")"
grep -q '{"name": "exercise 1: w-directional", "score": 1, "max_score": 1, "output": "alice.ini passes (rmse 0.0000, max 0)"}' "$json" ||
  fail "results.json: exercise 1 passed by alice: $(cat "$json")"
grep -q '"name": "exercise 2: highlight", "score": 0, .*"output": "h-other.ini: locked in this exercise: ' "$json" ||
  fail "results.json: exercise 2's reason"
grep -q '"score": 1$' "$json" || fail "results.json: the total"
# A default file that exists is not replaced; a named one is.
"$grade" "$file" "$T/class" >/dev/null 2>"$T/again.err"; rc=$?
[ $rc -eq 2 ] && grep -q "'grades.csv' exists: expected --csv grades.csv to replace it" "$T/again.err" ||
  fail "a second run over an existing grades.csv: exit $rc, $(cat "$T/again.err")"
out=$("$grade" "$file" "$T/one" --csv "$T/one.csv" --json "$T/one.json"); rc=$?
echo "$out"
[ $rc -eq 0 ] || fail "a passing class exits $rc, expected 0"
grep -qx 'alice.ini,w-directional,yes,0.0000,0,' "$T/one.csv" || fail "--csv names the CSV"
grep -q '"score": 1,' "$T/one.json" || fail "--json names results.json"
rm -f "$T/grades.csv" "$T/results.json"

# By id: alice's state answers exercise 1, not the depth exercise.
out=$("$grade" "$file" "$T/one" gouraud-depth); rc=$?
echo "$out"
[ $rc -eq 1 ] || fail "alice against gouraud-depth exits $rc, expected 1"
grep -Eq '^alice\.ini +FAIL +gouraud-depth ' <<<"$out" || fail "the row names gouraud-depth"
[ "$(grep -c '"max_score"' "$T/results.json")" -eq 1 ] &&
  grep -q '"name": "exercise 9: gouraud-depth", "score": 0' "$T/results.json" ||
  fail "results.json for one exercise: $(cat "$T/results.json")"
rm -f "$T/grades.csv" "$T/results.json"
out=$("$grade" "$file" "$T/one" 1); rc=$?
[ $rc -eq 0 ] || fail "alice against exercise 1 exits $rc, expected 0"
"$grade" "$file" "$T/one" no-such-id 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "an unknown id exits $rc, expected 2"
"$grade" "$file" 2>/dev/null; rc=$?
[ $rc -eq 2 ] || fail "bad usage exits $rc, expected 2"
# Names a grader's tools choke on: bytes that are not UTF-8 (results.json
# must be UTF-8 for Gradescope) and one a spreadsheet takes for a formula.
mkdir "$T/odd"
cp "$a" "$T/odd/bad"$'\xff\xfe'"name.ini"
cp "$a" "$T/odd/=HYPERLINK(\"http:x\").ini"
"$grade" "$file" "$T/odd" --csv "$T/odd.csv" --json "$T/odd.json" >/dev/null; rc=$?
[ $rc -eq 0 ] || fail "the odd names' class exits $rc, expected 0"
iconv -f UTF-8 -t UTF-8 "$T/odd.json" >/dev/null 2>&1 || fail "results.json is not UTF-8: $(od -c "$T/odd.json" | head)"
iconv -f UTF-8 -t UTF-8 "$T/odd.csv" >/dev/null 2>&1 || fail "grades.csv is not UTF-8"
grep -q "^badname.ini (the file's name is not UTF-8)" "$T/odd.csv" ||
  grep -q "^\"badname.ini (the file's name is not UTF-8)\"" "$T/odd.csv" || fail "the bad name's row: $(cat "$T/odd.csv")"
grep -q "^\"'=HYPERLINK(\"\"http:x\"\").ini\"," "$T/odd.csv" ||
  grep -q "^'=HYPERLINK" "$T/odd.csv" || fail "the formula's row is not led by a quote mark: $(cat "$T/odd.csv")"
! grep -q '^"*=' "$T/odd.csv" || fail "a CSV cell starts with '=': $(cat "$T/odd.csv")"
echo "ok: grade.sh grades a class"
