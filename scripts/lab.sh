#!/usr/bin/env bash
# The README's first command: set everything up and run the lab.  With a
# display it opens the window; without one it renders the three modes
# headless into PNGs and says where they are.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
build=${BUILD_DIR:-$here/build}
if [ -n "${DISPLAY:-}" ] && [ -x "$build/shading-lab" ]; then
  exec "$build/shading-lab" "$@"
fi
out=${OUT_DIR:-$here/out}
mkdir -p "$out"
if [ -z "${DISPLAY:-}" ]; then
  echo "lab: no display (DISPLAY is unset), so rendering the three modes headless instead"
fi
for mode in flat interpolate subdivide; do
  "$build/shading-render" --mode "$mode" --depth 3 --rotate 20,30 -o "$out/$mode.png" "$@"
  echo "lab: wrote $out/$mode.png"
done
