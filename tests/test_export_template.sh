#!/usr/bin/env bash
# test_export_template.sh - the C export's template (src/core/codegen/export/
# lab_program.c) is itself a program that builds and draws.
#   test_export_template.sh TEMPLATE RENDER COMPARE OUTDIR CASE
# CASE:
#   builds-sphere  the file as it is, headless (-DSHADING_EXPORT_HEADLESS
#                  -lOSMesa) and with GLUT (when glut.h is installed)
#   builds-fan     the same with -DSHADING_TEMPLATE_FAN, the fan's branch,
#                  which no build of the file as it is compiles
#   draws-default  the headless build, run, against shading-render's image
#                  of its default state (which the template's regions hold)
# Stricter than test_export.sh: -Wpedantic too, since this file is the
# source every export is cut from.
set -euo pipefail
template=$1 render=$2 compare=$3 outdir=$4 case=$5
cc=${CC:-cc}
flags=(-std=c99 -Wall -Wextra -Wpedantic -Werror)
dir=$outdir/$case
rm -rf "$dir"
mkdir -p "$dir"
build() { # extra flags...
  "$cc" "${flags[@]}" "$@" -DSHADING_EXPORT_HEADLESS "$template" -o "$dir/headless" -lOSMesa -lm
  if [ -e /usr/include/GL/glut.h ]; then
    "$cc" "${flags[@]}" "$@" "$template" -o "$dir/window" -lglut -lGL -lm
  else
    echo "note: no GL/glut.h, the GLUT build is skipped"
  fi
}
case $case in
  builds-sphere) build ;;
  builds-fan) build -DSHADING_TEMPLATE_FAN ;;
  draws-default)
    "$cc" "${flags[@]}" -DSHADING_EXPORT_HEADLESS "$template" -o "$dir/headless" -lOSMesa -lm
    "$dir/headless" "$dir/template.ppm"
    "$render" -o "$dir/rendered.png"
    "$compare" "$dir/template.ppm" "$dir/rendered.png" ;;
  *) echo "unknown case '$case'"; exit 2 ;;
esac
