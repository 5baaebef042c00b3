#!/usr/bin/env bash
# An exercise's hint and a saved answer in the real window, under Xvfb:
#   exercise_hint_save.sh LAB RENDER WINCMP EXERCISES.ini
# shading-lab opens at 600x600 on exercise 1 of the starter set
# (w-directional) with --trace, which prints after each frame the
# exercise's figures ("exercise=ID ... pass=yes|no"), the texts of its view
# as drawn ("view ...") and the HUD's lines ("hud ...").  The keys go
# through xdotool (XTEST, as a person's keyboard):
#   H  the first hint shows once: among the view's texts, not in the HUD
#      (its message is the same text), and the window's pixels change
#      (wincmp differ on two xwd captures) while the figures do not;
#   s  before solving: lab-0001.ini names the exercise and does not pass
#      (shading-render --check exits 1, "named_by=state");
#   w  solves it; s again: lab-0002.ini passes (exit 0, pass=yes) and
#      names w-directional.
set -u
lab=$1 render=$2 wincmp=$3 file=$4
SIZE=600x600
. "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
sl_harness window.exercise-hint-and-save shading-exercise-hint Xvfb xdotool xwd
sl_start_xvfb 241 280 1024x768x24 "$tmp" ||
  fail "no free X display from :241 to :280 (Xvfb said: $(tail -n 1 "$tmp/xvfb.log"))"

mkdir "$tmp/cwd"
(cd "$tmp/cwd" && exec "$lab" --trace --size "$SIZE" --exercise "$file") \
  >"$tmp/lab.out" 2>"$tmp/lab.err" &
lpid=$!

# frame_after N: the lines of the last frame drawn once N keys were
# handled (the trace flushes a frame's lines together) into $tmp/frame.
WAIT=60
frame_after() {
  local want=$1 i
  for i in $(seq $((WAIT * 20))); do
    if grep -q "^frame .* keys=$want " "$tmp/lab.out"; then
      awk -v k="keys=$want " '/^frame /{ok = index($0, k) > 0; if (ok) n = 0; next}
                              /^(exercise=|view |hud )/{if (ok) f[++n] = $0}
                              END{for (i = 1; i <= n; i++) print f[i]}' "$tmp/lab.out" >"$tmp/frame"
      return 0
    fi
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited while waiting for key $want"
    sleep 0.05
  done
  fail "no frame drawn after $want keys within $WAIT s"
}

# capture NAME: the window as xwd, after the frame is on the screen.
capture() {
  xwd -silent -id "$wid" -out "$tmp/$1.xwd" || fail "xwd could not capture the window"
}

frame_after 0
grep -q '^exercise=w-directional .* pass=no$' "$tmp/frame" ||
  fail "the first frame is not exercise w-directional, unsolved: $(cat "$tmp/frame")"
grep -q '^view hint ' "$tmp/frame" && fail "a hint shows before H: $(grep '^view hint' "$tmp/frame")"
figures0=$(grep '^exercise=' "$tmp/frame")

wid=$(xdotool search --pid "$lpid" --name '^shading-lab' | head -n 1)
[ -n "$wid" ] || fail "no shading-lab window found"
xdotool windowmove --sync "$wid" 0 0 >/dev/null 2>&1 || xdotool windowmove "$wid" 0 0
xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
# One key that changes nothing visible (p twice would; r keeps the start):
# the frame after it is settled, the capture compares with the next.
xdotool key --clearmodifiers r || fail "xdotool could not type r"
frame_after 1
sleep 0.3
capture before

xdotool key --clearmodifiers H || fail "xdotool could not type H"
frame_after 2
echo "after H:"; sed 's/^/  /' "$tmp/frame"
grep -q '^key .* name=H .*message=hint 1/3: ' "$tmp/lab.out" ||
  fail "the H key's message is not the first hint"
[ "$(grep -c '^view hint 1/3: ' "$tmp/frame")" -eq 1 ] ||
  fail "after H the view does not list hint 1/3 once: $(cat "$tmp/frame")"
grep -q '^hud .*hint' "$tmp/frame" &&
  fail "after H the HUD repeats the hint: $(grep '^hud .*hint' "$tmp/frame")"
[ "$(grep '^exercise=' "$tmp/frame")" = "$figures0" ] ||
  fail "H changed the figures: $figures0, then $(grep '^exercise=' "$tmp/frame")"
sleep 0.3
capture hint
"$wincmp" differ "$tmp/before.xwd" "$tmp/hint.xwd" >/dev/null ||
  fail "the window looks the same after H: no hint was drawn"

# saved N: the absolute path of the Nth "saved" line on stdout.
saved() {
  local n=$1 i
  for i in $(seq $((WAIT * 20))); do
    p=$(grep '^saved ' "$tmp/lab.out" | sed -n "${n}s/^saved //p")
    [ -n "$p" ] && { printf '%s\n' "$p"; return 0; }
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited while saving"
    sleep 0.05
  done
  fail "no 'saved' line number $n within $WAIT s"
}

xdotool key --clearmodifiers s || fail "xdotool could not type s"
png=$(saved 1)
ini=${png%.png}.ini
[ -f "$ini" ] || fail "s saved $png but no $ini beside it"
grep -qx 'exercise = w-directional' "$ini" ||
  fail "the unsolved state does not name its exercise: $(grep -n '^exercise' "$ini")"
out=$("$render" --exercise "$file" --check "$ini" 2>&1)
rc=$?
echo "unsolved: exit $rc: $out"
[ "$rc" -eq 1 ] && [[ $out == "exercise=w-directional rmse="*" pass=no named_by=state reason="?* ]] ||
  fail "the unsolved state: exit $rc, '$out' (expected 1 and w-directional's line, pass=no)"

xdotool key --clearmodifiers w || fail "xdotool could not type w"
frame_after 4
grep -q '^exercise=w-directional .* pass=yes$' "$tmp/frame" ||
  fail "after w the exercise is not solved: $(grep '^exercise=' "$tmp/frame")"
xdotool key --clearmodifiers s || fail "xdotool could not type s"
png=$(saved 2)
ini=${png%.png}.ini
[ -f "$ini" ] || fail "s saved $png but no $ini beside it"
grep -qx 'exercise = w-directional' "$ini" ||
  fail "the solved state does not name its exercise: $(grep -n '^exercise' "$ini")"
out=$("$render" --exercise "$file" --check "$ini" 2>&1)
rc=$?
echo "solved:   exit $rc: $out"
[ "$rc" -eq 0 ] && [[ $out == "exercise=w-directional rmse="*" pass=yes named_by=state" ]] ||
  fail "the solved state: exit $rc, '$out' (expected 0 and w-directional's line, pass=yes)"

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
echo "ok: H shows the hint once, s saves a state that names its exercise and grades"
