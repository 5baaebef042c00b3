#!/usr/bin/env bash
# test_scene_cli.sh - bad scene files through the front ends:
# exit 2, one line on stderr naming FILE:LINE, nothing drawn, existing
# output files (-o and --export-c) left byte for byte as they were; a
# good file renders.
#   test_scene_cli.sh SHADING_RENDER OUTDIR [SHADING_LAB]
set -euo pipefail
render=$1 out=$2 lab=${3:-}
rm -rf "$out"
mkdir -p "$out"
printf 'keep me' > "$out/keep.png"
printf 'keep me too' > "$out/keep.c"
fails=0
check() { # name line content
  local name=$1 line=$2 file=$out/$1.ini
  printf '%b' "$3" > "$file"
  set +e
  "$render" --scene "$file" -o "$out/keep.png" --export-c "$out/keep.c" 2> "$out/$name.err" >/dev/null
  local rc=$?
  set -e
  local msg
  msg=$(cat "$out/$name.err")
  if [ "$rc" -ne 2 ]; then echo "FAIL $name: exit $rc, expected 2"; fails=$((fails + 1)); return; fi
  if [ "$(wc -l < "$out/$name.err")" -ne 1 ]; then echo "FAIL $name: not one line: $msg"; fails=$((fails + 1)); return; fi
  case "$msg" in
    *"$file:$line: "*) ;;
    *) echo "FAIL $name: no '$file:$line:' in: $msg"; fails=$((fails + 1)); return ;;
  esac
  if [ "$(cat "$out/keep.png")" != 'keep me' ] || [ "$(cat "$out/keep.c")" != 'keep me too' ]; then
    echo "FAIL $name: an output file was touched"; fails=$((fails + 1)); return
  fi
  if [ -n "$lab" ] && [ -x "$lab" ]; then
    set +e
    DISPLAY= "$lab" --scene "$file" 2> "$out/$name.lab.err" >/dev/null
    rc=$?
    set -e
    if [ "$rc" -ne 2 ] || ! grep -q "$file:$line: " "$out/$name.lab.err"; then
      echo "FAIL $name: shading-lab exit $rc: $(cat "$out/$name.lab.err")"; fails=$((fails + 1)); return
    fi
  fi
  echo "ok   $name: $msg"
}
check unknown-section 2 '[model]\n[lamp]\n'
check unknown-key 2 '[light0]\nintensity = 1\n'
check wrong-count 3 '[light0]\n\ndiffuse = 1 1 1\n'
check not-a-number 2 '[material]\nshininess = shiny\n'
check nan 2 '[light1]\nposition = nan 0 1 0\n'
check infinity 2 '[model]\nambient = 0 0 -inf 1\n'
check cutoff 2 '[light0]\nspot_cutoff = 95\n'
check exponent 2 '[light0]\nspot_exponent = 300\n'
check shininess 2 '[material]\nshininess = 129\n'
check attenuation-negative 2 '[light0]\nattenuation = -1 0 0\n'
check attenuation-zero 2 '[light0]\nattenuation = 0 0 0\n'
check spot-direction-zero 2 '[light0]\nspot_direction = 0 0 0\n'
check light-index 4 '[light0]\n[light1]\n; too far\n[light8]\n'
check unclosed-section 1 '[light0\n'
# A PNG's signature: the first control byte, 0x1a, is on line 2.
check binary 2 '\x89PNG\r\n\x1a\n\x00\x00'
check long-line 1 "[light0]$(printf '%*s' 300 '')\n"
# The per-pixel views have no GL calls to export: exit 2, keep.c untouched.
for mode in reference error; do
  set +e
  "$render" --mode $mode --export-c "$out/keep.c" 2> "$out/export-$mode.err"
  rc=$?
  set -e
  if [ "$rc" -ne 2 ] || [ "$(cat "$out/keep.c")" != 'keep me too' ]; then
    echo "FAIL --export-c --mode $mode: exit $rc: $(cat "$out/export-$mode.err")"; fails=$((fails + 1))
  else echo "ok   --export-c --mode $mode: $(cat "$out/export-$mode.err")"; fi
done
# A scene file that writes out a preset draws the preset's image exactly.
same() { # file preset args...
  local file=$1 preset=$2
  shift 2
  local a b
  a=$("$render" --scene "$(dirname "$0")/../scenes/$file" "$@" --stats | grep '^hash=')
  b=$("$render" --scene "$preset" "$@" --stats | grep '^hash=')
  if [ "$a" != "$b" ]; then echo "FAIL scenes/$file differs from preset $preset: $a $b"; fails=$((fails + 1));
  else echo "ok   scenes/$file draws preset $preset ($a)"; fi
}
same lecture.ini lecture --mode subdivide --depth 3 --rotate 20,30
# The fan's fixed shade models equal the fan in the mode of that name.
pair() { # label args-a -- args-b
  local label=$1 a=() b=()
  shift
  while [ "$1" != -- ]; do a+=("$1"); shift; done
  shift
  b=("$@")
  local ha hb
  ha=$("$render" "${a[@]}" --stats | grep '^hash=')
  hb=$("$render" "${b[@]}" --stats | grep '^hash=')
  if [ "$ha" != "$hb" ]; then echo "FAIL $label: $ha $hb"; fails=$((fails + 1)); else echo "ok   $label ($ha)"; fi
}
pair "fan-flat in interpolate mode is GL_FLAT" --scene fan-flat --mode interpolate -- --scene fan --mode flat
pair "fan-smooth in flat mode is GL_SMOOTH" --scene fan-smooth --mode flat -- --scene fan --mode interpolate
same fan.ini fan --mode flat
same fan.ini fan --mode interpolate
# A good file draws, and replaces the output.
"$render" --scene "$(dirname "$0")/../scenes/spotlight.ini" -o "$out/keep.png"
if printf 'keep me' | cmp -s - "$out/keep.png"; then echo "FAIL good file: nothing drawn"; fails=$((fails + 1)); fi
exit $((fails > 0))
