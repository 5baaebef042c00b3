#!/usr/bin/env bash
# The error view by its definition, in the page and natively:
#   heat_check.sh SHADING_RENDER OUT_DIR
# For each state below, the compared mode's picture, the reference and the
# error view are drawn by one build, and web/heat_check.js holds the error
# view to the heat map of the first two.  So the page's error view is its
# own GL measured against the reference (which the page draws to the same
# bytes): where it differs from the native one (tests/web/cases.txt,
# mode-error), the page's shading does.  The scenes light every covered
# pixel (ambient light), so a picture's coverage is its pixels not black.
# Exit 0 when every check holds, 1 otherwise.
set -u
native=$1 out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$here" || exit 1
bad=0
# name | compared mode | the state's other flags
while IFS='|' read -r name mode args; do
  name=${name//[[:space:]]/} mode=${mode//[[:space:]]/}
  case $name in ''|'#'*) continue ;; esac
  read -r -a argv <<<"$args"
  for build in native web; do
    ok=true
    for view in "$mode" reference error; do
      flags=(--mode "$view" "${argv[@]}")
      [ "$view" = error ] && flags+=(--compared "$mode")
      png="$out/$name.$build.$view.png"
      if [ "$build" = native ]; then
        "$native" "${flags[@]}" -o "$png" 2>"$out/$name.$build.err" || ok=false
      else
        "$here/scripts/web.sh" --render "$png" -- "${flags[@]}" >/dev/null 2>"$out/$name.$build.err" || ok=false
      fi
    done
    if ! $ok; then
      printf '%-24s %-6s render failed: %s\n' "$name" "$build" "$(tail -n 1 "$out/$name.$build.err" | head -c 200)"
      bad=1; continue
    fi
    line=$(node "$here/web/heat_check.js" "$out/$name.$build.$mode.png" "$out/$name.$build.reference.png" \
      "$out/$name.$build.error.png") || bad=1
    printf '%-24s %-6s %s\n' "$name" "$build" "$line"
  done
done <<'CASES'
flat-lecture        | flat        | --rotate 20,30
interpolate-lecture | interpolate | --rotate 20,30
subdivide-d3        | subdivide   | --depth 3 --rotate 20,30
faceted-d2          | faceted     | --depth 2 --rotate 20,30
highlight-d4        | subdivide   | --scene highlight --depth 4 --rotate 20,30
point-d3            | interpolate | --scene point --depth 3 --rotate 10,40
CASES
exit $bad
