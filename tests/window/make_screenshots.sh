#!/usr/bin/env bash
# Makes the README's window screenshots under Xvfb (run on purpose, then
# look at them before committing):
#   tests/window/make_screenshots.sh BUILD_DIR OUT_DIR
# At the two sizes a class uses, 600x600 (a laptop) and 1280x960 (a
# projector, the text scale the window's size picks): window-hud.png: the
# window with its HUD; window-help.png: page 1 of the help beside the
# picture (h); window-compare.png: the compare view (c) with its HUD in the
# grid's empty cell and the error bar's numbers; window-panel.png: the code
# panel beside the picture (g); window-projector.png: a tour step with its
# caption at 1280x960; window-small.png: the help at 400x300, in pages;
# window-gizmo.png: a point light outside the view, named in the HUD;
# window-plate-small.png: the material plate's first page at 400x300.
set -euo pipefail
build=$1 out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tmp=$(mktemp -d)
xpid="" lpid=""
cleanup() {
  [ -n "$lpid" ] && kill "$lpid" 2>/dev/null && wait "$lpid" 2>/dev/null
  [ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
. "$here/xvfb.sh"
sl_start_xvfb 90 160 1600x1200x24 "$tmp" || { echo "no free X display" >&2; exit 1; }
mkdir -p "$out"

shot() { # NAME SIZE KEYS... -- ARGS...
  local name=$1 size=$2 keys=() args=()
  shift 2
  while [ $# -gt 0 ] && [ "$1" != -- ]; do keys+=("$1"); shift; done
  [ "${1:-}" = -- ] && shift
  args=("$@")
  "$build/shading-lab" --trace --size "$size" "${args[@]}" >"$tmp/out" 2>&1 &
  lpid=$!
  for _ in $(seq 1200); do grep -q "^frame" "$tmp/out" && break; sleep 0.05; done
  grep -q "^frame" "$tmp/out" || { echo "$name: no frame within 60 s" >&2; cat "$tmp/out" >&2; exit 1; }
  local wid
  wid=$(xdotool search --pid "$lpid" --name '^shading-lab' | head -n 1)
  xdotool windowmove --sync "$wid" 0 0
  xdotool windowfocus --sync "$wid"
  [ ${#keys[@]} -gt 0 ] && xdotool key --delay 50 "${keys[@]}"
  # The HUD's fps settles after a few frames: redraw with a key that
  # changes nothing visible twice (p twice).
  xdotool key --delay 200 p p
  sleep 1
  xwd -silent -id "$wid" -out "$tmp/$name.xwd"
  wincmp=$build/tests/wincmp; [ -x "$wincmp" ] || wincmp=$build/wincmp
  "$wincmp" png "$tmp/$name.xwd" "$out/$name.png"
  echo "wrote $out/$name.png"
  xdotool key q
  wait "$lpid" || true
  lpid=""
}
shot window-hud 600x600 -- --mode subdivide --depth 3 --rotate 20,30
shot window-help 600x600 h -- --mode interpolate --rotate 20,30
shot window-compare 1280x960 c -- --depth 3 --rotate 20,30
shot window-panel 1280x960 g -- --mode subdivide --depth 3 --rotate 20,30 --scene spot
shot window-projector 1280x960 Next -- --tour "$here/../../tours/lecture10.ini"
shot window-small 400x300 h -- --mode subdivide --depth 3
shot window-plate-small 400x300 P --
shot window-gizmo 600x600 z $(for i in $(seq 12); do printf "shift+Right "; done) -- --mode subdivide --depth 3 --scene point
