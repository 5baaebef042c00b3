#!/usr/bin/env bash
# The layers of src/ (README "Layout"), bottom up: core, gl, platform, app.
#   check_layers.sh SOURCE_DIR
# A module's layer is the folder of its .c file; a header include/shading/X.h
# belongs to the module X (headless.h to the platform's headless_*.c).  Fails,
# naming file and line, when a file includes a header of a layer above its
# own, when modules include each other's headers (two, or a longer ring),
# or when core code
# includes a GL or window-system header, or gl code a context's header.
set -u
top=$1
cd "$top" || exit 2
declare -A layer_of rank
rank=([core]=0 [gl]=1 [platform]=2 [app]=3)
for dir in core gl platform app; do
  for c in src/$dir/*.c; do
    [ -e "$c" ] || continue
    m=$(basename "$c" .c)
    layer_of[$m]=$dir
  done
done
layer_of[headless]=platform
bad=0
module_of_header() { basename "$1" .h; }
check_file() { # file layer
  local f=$1 own=$2 line n inc m l
  n=0
  while IFS= read -r line; do
    n=$((n + 1))
    case $line in
      '#include "shading/'*)
        inc=${line#*\"shading/}; inc=${inc%%\"*}
        m=$(module_of_header "$inc")
        l=${layer_of[$m]:-}
        if [ -z "$l" ]; then
          echo "$f:$n: includes shading/$inc, which belongs to no module under src/"; bad=1
        elif [ "${rank[$l]}" -gt "${rank[$own]}" ]; then
          echo "$f:$n: a $own file includes shading/$inc of the $l layer above it"; bad=1
        fi ;;
      '#include <GL/'*|'#include <EGL/'*)
        if [ "$own" = core ]; then echo "$f:$n: core includes a GL header: $line"; bad=1; fi
        case $line in *osmesa*|*glut*|*EGL/*)
          if [ "$own" = gl ]; then echo "$f:$n: gl includes a context's header: $line"; bad=1; fi ;;
        esac ;;
    esac
  done < "$f"
}
for m in "${!layer_of[@]}"; do
  l=${layer_of[$m]}
  for f in src/$l/$m.c include/shading/$m.h; do
    [ -f "$f" ] && check_file "$f" "$l"
  done
done
# No two modules include each other (through their headers or sources).
declare -A uses
for m in "${!layer_of[@]}"; do
  l=${layer_of[$m]}
  for f in src/$l/$m.c include/shading/$m.h; do
    [ -f "$f" ] || continue
    for inc in $(sed -n 's/^#include "shading\/\([a-z_0-9]*\)\.h".*/\1/p' "$f"); do
      [ "$inc" != "$m" ] && uses[$m:$inc]=1
    done
  done
done
for key in "${!uses[@]}"; do
  a=${key%%:*} b=${key#*:}
  if [ -n "${uses[$b:$a]:-}" ] && [[ $a < $b ]]; then
    echo "modules $a and $b include each other"; bad=1
  fi
done
# Nor in a longer ring (a includes b, b c, ... back to a): tsort names one.
loop=$(for key in "${!uses[@]}"; do echo "${key%%:*} ${key#*:}"; done | tsort 2>&1 >/dev/null)
if [ -n "$loop" ]; then
  echo "modules include each other in a ring: $(echo "$loop" | awk '/contains a loop/ { n++; next } n == 1 { sub(/^tsort: /, ""); printf "%s ", $0 }')"
  bad=1
fi
if [ $bad -ne 0 ]; then exit 1; fi
echo "layers: ${#layer_of[@]} modules, no include from a layer above, no cycle"
