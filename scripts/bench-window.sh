#!/usr/bin/env bash
# Benchmark (not a test): frames per second of shading-lab in a real window
# under Xvfb (Mesa llvmpipe through GLX), HUD on, 600x600 unless SIZE says.
#   scripts/bench-window.sh            # uses build/ (or $BUILD_DIR)
# Each state draws N frames back to back (--bench-frames: glutSwapBuffers
# and glFinish per frame, the first frame, which builds the mesh, untimed).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
lab=$build/shading-lab
size=${SIZE:-600x600}
[ -x "$lab" ] || { echo "bench-window: $lab not built (run scripts/setup.sh)" >&2; exit 1; }
for tool in Xvfb; do
  command -v "$tool" >/dev/null || { echo "bench-window: $tool is not installed" >&2; exit 1; }
done
tmp=$(mktemp -d)
xpid=""
cleanup() { [ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT

. "$here/tests/window/xvfb.sh"
sl_start_xvfb 90 160 1280x1024x24 "$tmp" || { echo "bench-window: no free X display" >&2; exit 1; }

echo "shading-lab in Xvfb, $size, $(nproc) cores; renderer: $("$lab" --size 64x64 --trace --bench-frames 2 | sed -n 's/^window [^ ]* renderer=\(.*\) depth_bits.*/\1/p')"
printf '%-34s %8s %10s\n' state fps ms/frame
run() { # LABEL FRAMES ARGS...
  local label=$1 frames=$2
  shift 2
  out=$("$lab" --size "$size" --bench-frames "$frames" "$@")
  printf '%-34s %8s %10s\n' "$label" "$(sed -n 's/^fps=//p' <<<"$out")" "$(sed -n 's/^frame_ms=//p' <<<"$out")"
}
run "default (flat, HUD on)" 600
run "interpolate" 600 --mode interpolate
run "subdivide depth 2 (default depth)" 600 --mode subdivide
run "subdivide depth 5" 200 --mode subdivide --depth 5
run "compare view, depth 2" 300 --compare
run "subdivide depth 8 (deepest +)" 15 --mode subdivide --depth 8
run "compare view, depth 8" 15 --compare --depth 8
