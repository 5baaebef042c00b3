#!/usr/bin/env bash
# The layers of src/ (docs/design.md "Shape"), bottom up: os, core, gl,
# platform, app.  A module is a path under src/ without its ending: src/core/geom/mesh.c
# and src/core/geom/mesh.h are the module core/geom/mesh, and its layer is the
# path's first folder.
#   check_layers.sh SOURCE_DIR [BUILD_DIR]
# Fails, naming file and line, when a file includes a header that is no
# module's, or one of a layer above its own; when modules include each other
# (two, or a longer ring); when core includes a GL or window-system header,
# or gl a context's header; when core or gl includes an operating system
# header (unistd.h, sys/*, windows.h...) instead of the os layer's.  With BUILD_DIR it also reads the compiled
# objects: every function a .c file exports must be declared in its own
# header, since a header that two .c files implement hides the second one's
# includes from the ring check.
set -u
top=$1
build=${2:-}
cd "$top" || exit 2
declare -A rank=([os]=0 [core]=1 [gl]=2 [platform]=3 [app]=4)
declare -A module uses incs
bad=0
while IFS= read -r f; do
  m=${f#src/}; m=${m%.*}
  module[$m]=1
done < <(find src -name '*.[ch]' -not -path 'src/core/codegen/export/*' | sort)
check_file() { # file module
  local f=$1 own=$2 line n inc m ol il
  ol=${own%%/*}
  n=0
  while IFS= read -r line; do
    n=$((n + 1))
    case $line in
      '#include "'*)
        inc=${line#*\"}; inc=${inc%%\"*}
        case $inc in
          */*) ;;
          *) echo "$f:$n: #include \"$inc\" does not name its folder"; bad=1; continue ;;
        esac
        m=${inc%.h}
        if [ -z "${module[$m]:-}" ]; then
          echo "$f:$n: includes $inc, which is no module under src/"; bad=1; continue
        fi
        il=${m%%/*}
        if [ "${rank[$il]}" -gt "${rank[$ol]}" ]; then
          echo "$f:$n: a $ol file includes $inc of the $il layer above it"; bad=1
        fi
        [ "$m" != "$own" ] && uses[$own:$m]=1
        incs[$f]="${incs[$f]:-} $m" ;;
      '#include <unistd.h>'*|'#include <fcntl.h>'*|'#include <sys/'*|'#include <threads.h>'*|\
      '#include <pthread.h>'*|'#include <windows.h>'*|'#include <io.h>'*|'#include <direct.h>'*)
        # The operating system is the os layer's (src/os): one place for
        # POSIX and Win32, so the core builds for both unchanged.  gl may
        # have windows.h, for wglGetProcAddress (GL's own entry point there).
        if [ "$ol" = core ] || { [ "$ol" = gl ] && [ "$line" != '#include <windows.h>' ]; }; then
          echo "$f:$n: $ol includes an operating system header, the os layer's: $line"; bad=1
        fi ;;
      '#include <GL/'*|'#include <EGL/'*)
        if [ "$ol" = core ] || [ "$ol" = os ]; then echo "$f:$n: $ol includes a GL header: $line"; bad=1; fi
        case $line in *osmesa*|*glut*|*EGL/*)
          if [ "$ol" = gl ]; then echo "$f:$n: gl includes a context's header: $line"; bad=1; fi ;;
        esac ;;
    esac
  done < "$f"
}
for m in "${!module[@]}"; do
  for f in src/$m.c src/$m.h; do
    [ -f "$f" ] && check_file "$f" "$m"
  done
done
# Each exported function is declared in the header of the file that
# defines it (the mains, which have no header, export only main).
checked=0
if [ -n "$build" ]; then
  while IFS= read -r obj; do
    rel=${obj#*/src/}; rel=${rel%.c.o}
    [ -n "${module[$rel]:-}" ] || continue
    checked=$((checked + 1))
    h=src/$rel.h
    # Symbols the compiler adds (ASan's __odr_asan.X, and the like) are not
    # the module's own.
    for sym in $(nm --defined-only -g "$obj" | awk '$2 ~ /^[TDRB]$/ && $3 !~ /^__|[.]/ { print $3 }'); do
      [ "$sym" = main ] && continue
      if [ ! -f "$h" ]; then
        # A backend: one of several files that implement one header
        # (platform/headless.h's headless_osmesa.c and headless_egl.c,
        # os/file.h's file_posix.c and file_win32.c), which its header
        # names.  Its includes are that module's.
        other=$(grep -lw -- "$sym" $(find src -name '*.h') 2>/dev/null | head -n 1)
        if [ -n "$other" ] && grep -qw -- "${rel##*/}\.c" "$other"; then
          om=${other#src/}; om=${om%.h}
          for inc in ${incs[src/$rel.c]:-}; do [ "$inc" != "$om" ] && uses[$om:$inc]=1; done
        else
          echo "src/$rel.c: exports $sym but has no header of its own ($h)"; bad=1
        fi
      elif ! grep -qw -- "$sym" "$h"; then
        other=$(grep -lw -- "$sym" $(find src -name '*.h') 2>/dev/null | head -n 1)
        echo "src/$rel.c: exports $sym, declared in ${other:-no header}, not in $h"; bad=1
      fi
    done
  done < <(find "$build/CMakeFiles" -path '*/src/*' -name '*.c.o' \
             \( -path '*shading_os.dir*' -o -path '*shading_core.dir*' -o -path '*shading_gl.dir*' -o -path '*shading_glut.dir*' \
                -o -path '*shading_headless.dir*' \) | sort)
  if [ "$checked" -eq 0 ]; then echo "no objects of src/ under $build"; bad=1; fi
fi
# No two modules include each other.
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
echo "layers: ${#module[@]} modules, no include from a layer above, no ring${build:+, $checked objects export only what their own header declares}"
