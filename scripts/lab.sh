#!/usr/bin/env bash
# The README's first command: set everything up and run the lab.  With a
# display it opens the window; without one it renders the three modes
# headless into PNGs and says where they are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# Only the two programs: the tests are scripts/test.sh's to build.
"$here/scripts/setup.sh" --only shading-lab shading-render
build=${BUILD_DIR:-$here/build}
if [ -z "${DISPLAY:-}" ]; then
  why="no display (DISPLAY is unset)"
elif ! xdpyinfo >/dev/null 2>&1; then
  # Probed first so that a window that fails later is not mistaken for
  # "no display": the lab's own exit status is passed on as it is.
  why="the display '$DISPLAY' does not answer"
else
  exec "$build/shading-lab" "$@"
fi
out=${OUT_DIR:-$here/out}
mkdir -p "$out"
# The window's own flags mean nothing to shading-render: drop them.
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --no-hud|--trace) ;;
    --bench-frames) shift ;;
    --bench-frames=*) ;;
    *) args+=("$1") ;;
  esac
  shift
done
set -- ${args[@]+"${args[@]}"}
echo "lab: $why, so no window: rendering the modes headless into PNGs instead"
for mode in flat interpolate subdivide; do
  "$build/shading-render" --mode "$mode" --depth 3 --rotate 20,30 -o "$out/$mode.png" "$@"
  echo "lab: wrote $out/$mode.png"
done
"$build/shading-render" --compare --depth 3 --rotate 20,30 --size 1200x400 -o "$out/compare.png" "$@"
echo "lab: wrote $out/compare.png (every mode side by side; the window's c key)"
echo "lab: for the window, run this again where an X display is available (DISPLAY set)"
