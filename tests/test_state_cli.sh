#!/usr/bin/env bash
# test_state_cli.sh - a saved state reopens exactly, through the command
# line (state_file.h):
#   render ARGS --keys K -o a.png --save-state s.ini
#   render --scene s.ini -o b.png              -> a.png == b.png, byte for byte
#   render --scene s.ini --save-state s2.ini   -> s2.ini == s.ini
# for every preset and for keys that change each part of the state; then
# flags after --scene override the file and flags before it do not.
#   test_state_cli.sh SHADING_RENDER OUTDIR
set -euo pipefail
render=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fails=0 n=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

trip() { # name args...
  local name=$1
  shift
  local d=$out/$name
  mkdir -p "$d"
  if ! "$render" "$@" -o "$d/a.png" --save-state "$d/s.ini" 2>"$d/err"; then
    fail "$name: the first render failed: $(cat "$d/err")"; return
  fi
  if ! "$render" --scene "$d/s.ini" -o "$d/b.png" --save-state "$d/s2.ini" 2>"$d/err"; then
    fail "$name: --scene s.ini failed: $(cat "$d/err")"; return
  fi
  n=$((n + 1))
  if ! cmp -s "$d/a.png" "$d/b.png"; then
    fail "$name: the reopened state draws another image ($*)"; return
  fi
  if ! cmp -s "$d/s.ini" "$d/s2.ini"; then
    fail "$name: the reopened state saves other text: $(diff "$d/s.ini" "$d/s2.ini" | head -4 | tr '\n' ' ')"
    return
  fi
  echo "ok   $name: $(md5sum <"$d/a.png" | cut -c1-12)"
}

# Every preset, turned and subdivided so that every light shows.
presets=$("$render" --scene no-such-preset -o "$out/x.png" 2>&1 | sed -n 's/.*one of //p' | tr -d ',' || true)
[ -n "$presets" ] || { echo "FAIL: no preset list in the unknown-scene message"; exit 1; }
for p in $presets; do
  trip "preset-$p" --scene "$p" --keys '3++<left><up>'
done
# Keys that change each part of the state.
trip modes-1 --keys 1
trip modes-2 --keys '2<right>'
trip modes-4-reference --scene highlight --keys '34'
trip modes-5-error --scene spot --keys '2+5'
trip line-mode --keys '3+p<left><left>'
trip rotations --keys '<left><left><down><down><down>' --rotate 12.5,-40
trip lights-cycle --keys 'lll3'
trip lights-back --keys 'LL3+'
trip materials --scene highlight --keys 'tttt3'
trip materials-back --scene spot --keys 'TT3'
trip shininess --scene highlight --keys 'nnnn3'
trip light-colours --scene point --keys 'aaaddxxx3'
trip light-colours-down --scene point --keys 'AAADDXX3'
trip light-moves --scene point --keys '<s-left><s-up><s-up>3'
trip normalization --keys 'ooo3'
trip normalization-all --keys 'ooooooo3'
trip depth-cap --keys '3++++++++'
trip compare --scene spot --keys 'c'
trip gizmo --scene spot --keys 'z3'
trip plate --scene highlight --keys 'P3'
trip materials-flag --materials --scene highlight --mode subdivide --depth 2 --size 400x300
trip panel-edits --scene spot --keys '3<tab><tab><up><up><s-up>'
trip panel-cutoff --scene spot --keys "3$(printf '<tab>%.0s' $(seq 1 24))<up><up><up>"
trip panel-shininess --scene highlight --keys '3g<s-tab><s-tab><s-tab><s-tab><up><up>'
trip light-frames --scene two-lights --keys '3+ff<left><up>'
trip clip-two-sided --scene highlight --keys '3+WW<left><left>'
trip camera --scene spot --keys '3v[[{'
trip size --size 320x200 --keys '3+<right>'
trip draw-immediate --draw immediate --keys '3+'
trip file-scene --scene "$(dirname "$0")/../scenes/every-key.ini" --keys '3+<left>'

# Flags after --scene override the file; flags before it do not.
base=$out/override
mkdir -p "$base"
"$render" --keys '3++' --stats -o "$base/a.png" --save-state "$base/s.ini" >/dev/null
depth_of() { "$render" "$@" --stats | sed -n 's/^depth=//p'; }
got=$(depth_of --scene "$base/s.ini" --depth 1)
[ "$got" = 1 ] && echo "ok   --depth after --scene wins: depth=$got" ||
  fail "--scene s.ini --depth 1 drew depth $got"
got=$(depth_of --depth 1 --scene "$base/s.ini")
[ "$got" = 4 ] && echo "ok   --scene after --depth wins: depth=$got" ||
  fail "--depth 1 --scene s.ini drew depth $got, expected the file's 4"
"$render" --scene "$base/s.ini" --size 64x48 -o "$base/small.png"
"$render" --keys '3++' --size 64x48 -o "$base/small-keys.png"
cmp -s "$base/small.png" "$base/small-keys.png" && echo "ok   --size after --scene wins" ||
  fail "--scene s.ini --size 64x48 differs from the keys at 64x48"
# The state to standard output is the file's text.
"$render" --keys '3++' --save-state - >"$base/stdout.ini"
cmp -s "$base/stdout.ini" "$base/s.ini" && echo "ok   --save-state - writes the same text" ||
  fail "--save-state - differs from the file"

echo "$n round trips, $fails failures"
[ "$fails" -eq 0 ] && [ "$n" -gt 40 ]
