#!/usr/bin/env bash
# make.sh - how tests/saved/files was made, once, by the lab of 2026-12-24:
# the files a student of that lab could have saved (states from
# --save-state and from the window's s key, a scene, a tour, an exercise
# file), each with the picture it drew then.  check.sh opens them with
# today's lab.  Never rerun it to make a failing check pass: a file that no
# longer draws its picture is a student's work lost.  (Rerun only to add
# files, into an empty directory, with the lab of the day they stand for.)
#   make.sh BUILD_DIR FILES_DIR
set -euo pipefail
build=$(cd "$1" && pwd) files=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
render=$build/shading-render lab=$build/shading-lab
[ -z "$(ls -A "$files" 2>/dev/null)" ] || { echo "make.sh: $files is not empty" >&2; exit 2; }
mkdir -p "$files"
cd "$files"
cases=../cases.txt
cat >"$cases" <<'HEAD'
# The saved files and what check.sh does with each (written by make.sh):
#   name | draw  | shading-render arguments: they draw name.png
#   name | grade | arguments: their output and exit status are name.txt
# Arguments run in this directory.  A state that shows text (compare
# labels, the plate's) is drawn with the key that hides the text: the text's
# font is not what the file saved.
HEAD
S=128x128

state() { # name args...: a state saved by --save-state, and its picture
  local name=$1
  shift
  "$render" "$@" --size "${SIZE:-$S}" --save-state "$name.ini"
  draw "$name" --scene "$name.ini" ${HIDE:+--keys "$HIDE"}
}
draw() { # name args...: what args draw today is name.png
  local name=$1
  shift
  "$render" "$@" -o "$name.png"
  echo "$name | draw | $*" >>"$cases"
}
grade() { # name args...
  local name=$1 rc=0
  shift
  "$render" "$@" >"$name.txt" 2>&1 || rc=$?
  echo "exit=$rc" >>"$name.txt"
  echo "$name | grade | $*" >>"$cases"
}

# States across the modes and the state's parts.
state state-flat --mode flat
state state-interpolate-line --mode interpolate --polygon line --rotate 20,30
state state-subdivide-keys --scene highlight --keys '3++<left><up>'
state state-reference --scene highlight --keys 34 --rotate 20,30
state state-error --scene spot --keys '2+5'
state state-faceted-average-octahedron-bisect --mode faceted --depth 3 --normals average \
  --solid octahedron --subdivision bisect --rotate 10,20
state state-adaptive-line --scene highlight --mode subdivide --depth 4 --subdivision adaptive \
  --polygon line --rotate 20,30
state state-tetrahedron-sphere-normals --mode interpolate --solid tetrahedron --normals sphere \
  --depth 2
state state-lights-materials --keys 'llltttt3+'
state state-lights-back --scene spot --keys 'LLTT3'
state state-panel-edits --scene spot --keys '3<tab><tab><up><up><s-up>'
state state-shininess --scene highlight --keys '3g<s-tab><s-tab><s-tab><s-tab><up><up>'
state state-light-moves --scene point --keys '<s-left><s-up><s-up>3'
state state-light-colours --scene point --keys 'aaaddxxx3'
state state-normalization --keys 'ooo3'
state state-clip-two-sided --scene highlight --keys '3+WW<left><left>'
state state-draw-immediate --draw immediate --keys '3+'
state state-depth-auto --scene highlight --mode subdivide --depth auto
state state-compared-faceted --scene highlight --mode error --compared faceted --depth 2
# Light frames, the light's angle and the camera.
state state-light-frame-eye --scene two-lights --light-frame eye --orbit 30,15 --keys '3+'
state state-light-frame-model --scene highlight --light-frame model --rotate 40,60 --mode subdivide
state state-light-frames-keys --scene two-lights --keys '3+ff<left><up>'
state state-light-angle --scene highlight --light-angle 40 --mode subdivide --depth 3
state state-camera --scene spot --camera perspective --orbit 25,-10 --keys '3v[[{'
state state-camera-keys --scene highlight --keys '3v]]}}'
# Overlays that show in the image.
state state-gizmo --scene spot --keys 'z3'
SIZE=320x128 HIDE=c state state-compare --scene spot --compare
SIZE=320x160 HIDE=c state state-compare-normalize --compare-set normalize
SIZE=320x128 HIDE=c state state-compare-shading --compare-set shading --scene highlight
SIZE=256x128 HIDE=c state state-compare-viewer --compare-set viewer --scene highlight
SIZE=256x192 HIDE=P state state-plate --materials --scene highlight --mode subdivide --depth 2
# A scene file of its own (every key the format has), as students write them.
cp "$src/scenes/every-key.ini" scene-every-key.ini
cp "$src/scenes/spotlight.ini" scene-spotlight.ini
draw scene-every-key --scene scene-every-key.ini --mode subdivide --depth 3 --rotate 20,30 --size $S
draw scene-spotlight --scene scene-spotlight.ini --mode interpolate --size $S
state state-scene-file --scene scene-every-key.ini --keys '3+<left>'
# The exercise file, and states saved on its exercises.
cp "$src/exercises/lecture10.ini" exercises.ini
count=$(grep -c '^\[exercise\]' exercises.ini)
for n in $(seq "$count"); do
  draw "$(printf 'exercise-start-%02d' "$n")" --exercise exercises.ini --step "$n" --size 96x96
done
state state-exercise-unsolved --exercise exercises.ini --step 1
state state-exercise-solved --exercise exercises.ini --step 2 --keys xxxxxxxxxxxxxxxxxxxx
grade grade-exercise-unsolved --exercise exercises.ini --check state-exercise-unsolved.ini
grade grade-exercise-solved --exercise exercises.ini --check state-exercise-solved.ini
grade grade-unnamed --exercise exercises.ini --check state-subdivide-keys.ini
# The tour, with the scene files it names, every step.
mkdir tour
cp "$src/tours/lecture10.ini" tour/lecture10.ini
cp -r "$src/tours/scenes" tour/scenes
steps=$(grep -c '^\[step\]' tour/lecture10.ini)
for n in $(seq "$steps"); do
  hide=""
  "$render" --tour tour/lecture10.ini --step "$n" --save-state - | grep -q '^compare = true' && hide=c
  draw "$(printf 'tour-step-%02d' "$n")" --tour tour/lecture10.ini --step "$n" --size 96x96 \
    ${hide:+--keys $hide}
done

# States saved by the window's s key (lab-NNNN.ini), under Xvfb.
. "$src/tests/window/xvfb.sh"
tmp=$(mktemp -d)
sl_start_xvfb 78 90 1024x768x24 "$tmp" || { echo "make.sh: no X display" >&2; exit 1; }
mkdir "$tmp/cwd"
(cd "$tmp/cwd" && exec "$lab" --size 200x200) >"$tmp/lab.out" 2>&1 &
lpid=$!
for _ in $(seq 100); do
  wid=$(xdotool search --pid "$lpid" --name '^shading-lab' 2>/dev/null | head -n 1) && [ -n "$wid" ] && break
  sleep 0.1
done
press() { xdotool key --window "$wid" --delay 80 "$@"; sleep 0.5; }
press 3 plus Left Left Up s
press 2 l l t Right s
press 6 p Down Down v bracketleft s
press c s
sleep 1
kill "$lpid" "$xpid"
wait "$lpid" "$xpid" 2>/dev/null || true
i=0
for f in "$tmp"/cwd/*.ini; do
  i=$((i + 1))
  name=$(printf 'window-%02d' "$i")
  cp "$f" "$name.ini"
  hide=""
  grep -q '^compare = true' "$name.ini" && hide=c
  draw "$name" --scene "$name.ini" ${hide:+--keys $hide}
done
rm -rf "$tmp"
echo "made $(grep -c '|' "$cases") cases in $files"
