#!/usr/bin/env bash
# The layer check bites: each fault planted in a copy of src/ must fail it.
#   check_layers_plants.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
plant() { # name command...: copy, plant, expect a failure naming the fault
  local name=$1; shift
  rm -rf "$tmp/t"; mkdir -p "$tmp/t"; cp -r "$src/src" "$tmp/t/src"
  (cd "$tmp/t" && "$@")
  if out=$(bash "$here/check_layers.sh" "$tmp/t" "${PLANT_BUILD:-}" 2>&1); then
    echo "FAIL $name: the check passed: $out"; fails=$((fails + 1))
  else
    echo "ok   $name: $(echo "$out" | head -n 1)"
  fi
}
# A core file including the GL layer.
plant include-from-above sed -i '1i #include "gl/render.h"' src/core/geom/mesh.c
# The os layer below core: an os file including core.
plant os-includes-core sed -i '1i #include "core/geom/mesh.h"' src/os/path.c
# The core calling the system past the os layer.
plant core-includes-unistd sed -i '1i #include <unistd.h>' src/core/geom/mesh_cache.c
# An include that does not name its folder.
plant include-without-folder sed -i '1i #include "mesh.h"' src/core/geom/mesh_cache.c
# The circle the old check missed: scene_file.c and state_file.c, whose
# modules once shared the header scene.h.
plant ring-scene-state sed -i '1i #include "core/formats/state_file.h"' src/core/formats/scene_file.c
# A longer ring: mesh -> frame -> state -> mesh.
plant ring-of-three sed -i '1i #include "core/state/frame.h"' src/core/geom/mesh.c
# A .c file that implements another module's header: its objects show it.
plant_object() {
  mkdir -p "$tmp/b/CMakeFiles/shading_core.dir/src/core/formats"
  printf '#include "core/scene/scene.h"\nbool sl_scene_validate(const sl_scene *s, char *e, size_t n) { (void)s; (void)e; (void)n; return 1; }\n' \
    > src/core/formats/scene_extra.c
  cc -c -I"$build/layers/core" src/core/formats/scene_extra.c \
     -o "$tmp/b/CMakeFiles/shading_core.dir/src/core/formats/scene_extra.c.o"
}
PLANT_BUILD=$tmp/b plant exports-another-header plant_object
# And the unplanted tree passes, so the failures above are the plants'.
if ! out=$(bash "$here/check_layers.sh" "$src" "$build" 2>&1); then
  echo "FAIL the tree itself: $out"; fails=$((fails + 1))
fi
[ $fails -eq 0 ] && echo "all plants caught" || exit 1
