#!/usr/bin/env bash
# An exercise solved in the real window, by keys, under Xvfb:
#   exercise_window.sh LAB EXERCISES.ini
# shading-lab opens on exercise 1 of the starter set (w-directional: the
# point light made distant) with --trace, which prints after each frame
# the exercise's figures as the window measured them from its two halves:
# "exercise=ID rmse=... max=... pass=yes|no".  The test checks that the
# start is not solved, types the answer (w), and checks that the lab says
# it is solved; then '.' offers the next exercise, not solved yet, and q
# quits with status 0.  The keys go through xdotool (XTEST, as a person's
# keyboard).
set -u
lab=$1 file=$2
# Wide enough to hold the exercise's 512x512, where the window's verdict
# is --check's; a smaller window gives figures and no verdict.
SIZE=1100x560
. "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
sl_harness window.exercise shading-exercise-window Xvfb xdotool
sl_start_xvfb 161 200 1024x768x24 "$tmp" ||
  fail "no free X display from :161 to :200 (Xvfb said: $(tail -n 1 "$tmp/xvfb.log"))"

mkdir "$tmp/cwd"
(cd "$tmp/cwd" && exec "$lab" --no-hud --trace --size "$SIZE" --exercise "$file") \
  >"$tmp/lab.out" 2>"$tmp/lab.err" &
lpid=$!

# Sets ex_line to the exercise line of the last frame drawn once $1 keys
# were handled (the trace flushes a frame's lines together); empty when
# that frame has none.  Fails when no such frame comes within $WAIT s.
WAIT=60
exercise_after() {
  local want=$1 i
  for i in $(seq $((WAIT * 20))); do
    if grep -q "^frame .* keys=$want " "$tmp/lab.out"; then
      ex_line=$(awk -v k="keys=$want " '/^frame /{ok = index($0, k) > 0; if (ok) e = ""; next}
                                        /^exercise=/{if (ok) e = $0} END{print e}' "$tmp/lab.out")
      return 0
    fi
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited while waiting for key $want"
    sleep 0.05
  done
  fail "no frame drawn after $want keys within $WAIT s"
}

exercise_after 0
first=$ex_line
[ -n "$first" ] ||
  fail "the first frame has no exercise= line: the window draws no exercise view"
echo "start:  $first"
[[ $first == "exercise=w-directional rmse="*" pass=no" ]] ||
  fail "the start should be exercise w-directional, not solved: $first"

wid=$(xdotool search --pid "$lpid" --name '^shading-lab' | head -n 1)
[ -n "$wid" ] || fail "no shading-lab window found"
xdotool windowmove --sync "$wid" 0 0 >/dev/null 2>&1 || xdotool windowmove "$wid" 0 0
xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"

# The answer: w makes light 0 directional.
xdotool key --clearmodifiers w || fail "xdotool could not type w"
exercise_after 1
solved=$ex_line
echo "w:      $solved"
[[ $solved == "exercise=w-directional rmse="*" max="*" pass=yes" ]] ||
  fail "after w the lab does not say the exercise is solved: $solved"
grep -q '^key .* name=w .*message=light 0 (directional): w = 0: parallel rays' "$tmp/lab.out" ||
  fail "the w key's message is missing from the trace"

# '.': the next exercise, offered and not solved by the last one's state.
xdotool key --clearmodifiers period || fail "xdotool could not type ."
exercise_after 2
next=$ex_line
echo ".:      $next"
[[ $next == "exercise=highlight rmse="*" pass=no" ]] ||
  fail "after . the lab should show exercise highlight, not solved: $next"

xdotool key --clearmodifiers q || fail "xdotool could not type q"
for _ in $(seq $((WAIT * 20))); do
  kill -0 "$lpid" 2>/dev/null || break
  sleep 0.05
done
kill -0 "$lpid" 2>/dev/null && fail "shading-lab still running after q"
wait "$lpid"
st=$?
lpid=""
[ "$st" -eq 0 ] || fail "shading-lab exited with $st after q, expected 0"
echo "ok: exercise 1 solved by keys in the window, the lab said so"
