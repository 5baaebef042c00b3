#!/usr/bin/env bash
# A burst of random keys and mouse strokes through the real window:
#   flood_window.sh LAB RENDER WINCMP OUTDIR [COUNT] [SEED]
# Starts its own Xvfb, opens shading-lab --no-hud --trace, types COUNT
# (default 200) keys drawn from a fixed seed with xdotool, with a mouse
# stroke (a left, Shift+left or right drag, or wheel clicks) after every
# tenth key, and checks:
#   - every traced frame's state is in range (a known mode, depth 0-8,
#     angles in [0, 360), size as asked) and the lab is still running;
#   - mesh_builds never grows on a frame whose (mode, depth, compare) was
#     drawn before: a depth visited twice is built once;
#   - the last frame equals shading-render --keys of the keys the lab's trace
#     says it handled: the typed ones and those the mouse sent (mouse.h).
set -u
lab=$1 render=$2 wincmp=$3 outdir=$4 count=${5:-200} seed=${6:-7}
SIZE=160x120
. "$(dirname "${BASH_SOURCE[0]}")/window/xvfb.sh"
TRACE_LINES=5
sl_harness flood.window shading-flood Xvfb xdotool xwd
# A free display of our own, apart from the window tests' :90-:160.
sl_start_xvfb 170 230 640x480x24 "$tmp" || fail "no free X display from :170 to :230"

# The keys, from a fixed seed (bash's RANDOM is seeded by assignment): the
# mode keys, depth, polygon, compare, arrows and reset - not s, h, q, Esc.
names=(1 2 3 4 5 m plus minus equal p c Left Right Up Down r)
RANDOM=$seed
keys=()
for _ in $(seq "$count"); do keys+=("${names[RANDOM % ${#names[@]}]}"); done

(cd "$tmp" && exec "$lab" --no-hud --trace --size "$SIZE") >"$tmp/lab.out" 2>"$tmp/lab.err" &
lpid=$!
for _ in $(seq 1200); do
  grep -q '^frame ' "$tmp/lab.out" 2>/dev/null && break
  kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited at start"
  sleep 0.05
done
wid=$(xdotool search --pid "$lpid" --name '^shading-lab' | head -n 1)
[ -n "$wid" ] || fail "no shading-lab window"
xdotool windowmove --sync "$wid" 0 0 >/dev/null 2>&1 || xdotool windowmove "$wid" 0 0
xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"

# A mouse stroke inside the 160x120 window, from the same seed: a drag of
# up to 60 pixels each way with the left button, Shift+left or the right
# button, or one to three wheel clicks.
stroke() {
  local kind=$((RANDOM % 4)) x=$((20 + RANDOM % 120)) y=$((20 + RANDOM % 80))
  local dx=$((RANDOM % 121 - 60)) dy=$((RANDOM % 121 - 60)) i
  if [ $kind -eq 3 ]; then
    xdotool mousemove --sync "$x" "$y"
    for ((i = 0; i <= RANDOM % 3; i++)); do xdotool click $((4 + RANDOM % 2)); done
    return
  fi
  local button=$([ $kind -eq 2 ] && echo 3 || echo 1)
  [ $kind -eq 1 ] && xdotool keydown shift
  xdotool mousemove --sync "$x" "$y" mousedown "$button"
  for i in 1 2 3; do xdotool mousemove --sync $((x + dx * i / 3)) $((y + dy * i / 3)); done
  xdotool mouseup "$button"
  [ $kind -eq 1 ] && xdotool keyup shift
  return 0
}

# In chunks, so that a slow deep frame cannot let X drop typed keys.
strokes=0
for ((i = 0; i < count; i += 10)); do
  xdotool key --clearmodifiers --delay 10 "${keys[@]:i:10}" || fail "xdotool could not type"
  stroke || fail "xdotool could not move the mouse"
  strokes=$((strokes + 1))
done
# The mouse sends a number of keys that only the lab knows: wait until the
# trace stands still and its last frame has seen every key it logged.
settled() {
  local n last
  n=$(grep -c '^key ' "$tmp/lab.out")
  last=$(grep '^frame ' "$tmp/lab.out" | tail -n 1)
  [ "$n" -ge "$count" ] && [[ $last == *" keys=$n "* ]]
}
for _ in $(seq 2400); do
  kill -0 "$lpid" 2>/dev/null || fail "shading-lab died during the burst"
  if settled; then
    sleep 0.5
    settled && break
  fi
  sleep 0.05
done
settled || fail "no frame after all keys within 120 s (last: $(grep '^frame ' "$tmp/lab.out" | tail -n 1))"
handled=$(grep -c '^key ' "$tmp/lab.out")
echo "typed $count keys and $strokes mouse strokes: the lab handled $handled keys"

# Every frame in range; builds only for states not drawn before.
awk -v size="$SIZE" '
  /^frame / {
    for (i = 2; i <= NF; i++) { split($i, kv, "="); f[kv[1]] = kv[2] }
    split(f["rotate"], r, ",")
    if (f["mode"] !~ /^(flat|interpolate|subdivide|reference|error|faceted)$/) { print "bad mode: " $0; bad = 1 }
    if (f["depth"] < 0 || f["depth"] > 8) { print "depth out of range: " $0; bad = 1 }
    if (r[1] < 0 || r[1] >= 360 || r[2] < 0 || r[2] >= 360) { print "rotation out of range: " $0; bad = 1 }
    if (f["size"] != size) { print "size changed: " $0; bad = 1 }
    state = f["mode"] " " f["depth"] " " f["compare"]
    if ((state in seen) && f["mesh_builds"] > builds) { print "mesh built again for a state drawn before: " $0; bad = 1 }
    seen[state] = 1; builds = f["mesh_builds"]; frames++
  }
  END { printf "frames=%d distinct_states=%d mesh_builds=%d\n", frames, length(seen), builds; exit bad }
' "$tmp/lab.out" || fail "a traced frame broke an invariant"

# What the lab handled, in --keys' spelling, from its trace.
handled_seq=$(sed -n 's/^key [0-9]* name=\([^ ]*\) .*/\1/p' "$tmp/lab.out" | tr -d '\n')
"$render" --size "$SIZE" --keys "$handled_seq" -o "$tmp/render.png" ||
  fail "shading-render --keys failed"
for _ in 1 2 3 4 5; do
  xwd -silent -id "$wid" -out "$tmp/win.xwd" && "$wincmp" png "$tmp/win.xwd" "$tmp/win.png" &&
    "$wincmp" same "$tmp/win.png" "$tmp/render.png" "$outdir" flood >"$tmp/cmp.txt" && {
      echo "after $handled keys: the window equals shading-render --keys ($(head -n 1 "$tmp/cmp.txt"))"
      exit 0
    }
  sleep 0.2
done
cat "$tmp/cmp.txt"
fail "the window after $handled keys differs from shading-render --keys '$handled_seq'"
