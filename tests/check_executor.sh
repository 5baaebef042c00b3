#!/usr/bin/env bash
# The executor of the frame's call list asks core nothing: every symbol
# gl/calls_run.c's object needs is GL's, the gl layer's (gl_mesh.h) or the
# mesh's own arithmetic that the slides' recursion shares with the cached
# mesh (mesh.h).  Any other core function it calls fails, by name.
#   check_executor.sh BUILD_DIR
set -u
obj=$(find "$1" -path '*shading_gl.dir/src/gl/calls_run.c.o' | head -n 1)
if [ -z "$obj" ]; then echo "no calls_run.c.o under $1"; exit 2; fi
allowed=' sl_ico_faces sl_ico_vertices sl_sphere_midpoint sl_triangle_normal '
bad=0 n=0
for sym in $(nm -u "$obj" | awk '{ print $2 }'); do
  n=$((n + 1))
  case $sym in
    gl[A-Z]*|sl_gl_*|sin|cos|sincos) ;;
    # The sanitizers' instrumentation (the SHADING_SANITIZE build), which
    # the compiler adds to every function: no call of ours.
    __asan_*|__ubsan_*|__sanitizer_*) ;;
    *) case $allowed in
         *" $sym "*) ;;
         *) echo "calls_run.c calls $sym, outside GL and the mesh's arithmetic"; bad=1 ;;
       esac ;;
  esac
done
[ "$bad" = 0 ] && echo "executor: $n symbols, all GL, gl_mesh.h or mesh.h's arithmetic"
exit $bad
