#!/usr/bin/env bash
# The lab in a browser (README "In a browser"): builds build-web/, a folder
# of static files (index.html, the js and wasm, the packed scenes, tours
# and exercises) that any web server can serve.
#   web.sh                          install what is missing, build build-web/
#   web.sh --serve [PORT]           serve build-web/ on localhost (default 8080)
#   web.sh --render OUT.png -- ARGS...
#                                   ARGS (shading-render's flags) drawn in
#                                   headless Chromium through the web build
#   web.sh --run -- ARGS...         shading-render ARGS in the page: its output,
#                                   its files (-o, --save-state...) and status
#   web.sh --check-gl4es            the checks of the gl4es patches, in the page
# GL comes from gl4es (github.com/ptitSeb/gl4es, MIT), GL 1.x on WebGL,
# built from the vendored tarball with the patches in patches/gl4es/.
# Exit: 0 done, 1 a build or browser failure, 2 bad usage.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${WEB_BUILD_DIR:-$here/build-web}
. "$here/scripts/vendor.sh" # vendor: the vendored sources (SL_VENDOR)
gl4es_tar=$vendor/gl4es-17f0894.tar.gz
inih_dir=$vendor/inih-r55
# Debian's emscripten finds acorn through NODE_PATH.
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}
chromium=${CHROMIUM:-/usr/lib/chromium/chromium-headless-shell}

die() { echo "web: $*" >&2; exit "${2:-1}"; }

install_missing() {
  local missing=() p
  while read -r p; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done < <(grep -v '^\s*#' "$here/web/packages.txt" | awk 'NF {print $1}')
  ((${#missing[@]})) || return 0
  echo "web: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# gl4es: unpacked afresh into build-web/ whenever the tarball or a patch is
# newer than the library, so a patch never lands on a tree it was already
# applied to; the vendored tarball itself is never touched.
build_gl4es() {
  # gl4es writes its library into its source tree (lib/libGL.a).
  local src=$out/gl4es-src bld=$out/gl4es-build lib=$out/gl4es-src/lib/libGL.a p
  [ -f "$gl4es_tar" ] || die "gl4es tarball '$gl4es_tar' is missing: expected the vendored gl4es-17f0894.tar.gz (set SL_VENDOR to its folder)"
  if [ -f "$lib" ] && [ -z "$(find "$gl4es_tar" "$here/patches/gl4es" -newer "$lib" -print -quit)" ]; then
    return 0
  fi
  rm -rf "$src" "$bld"
  mkdir -p "$src"
  tar -xzf "$gl4es_tar" -C "$src" --strip-components=1
  for p in "$here"/patches/gl4es/*.patch; do
    [ -e "$p" ] || continue
    # patch(1), not git apply: inside a clone, git apply skips the paths of
    # a tree that git ignores (build-web/), silently.
    patch -d "$src" -p1 --batch --forward --quiet <"$p" || die "patch $(basename "$p") does not apply to gl4es"
  done
  echo "web: building gl4es ($(ls "$here"/patches/gl4es/*.patch 2>/dev/null | wc -l) patches)"
  emcmake cmake -S "$src" -B "$bld" -DNOX11=ON -DNOEGL=ON -DSTATICLIB=ON \
    -DCMAKE_BUILD_TYPE=Release >"$out/gl4es-cmake.log" 2>&1 ||
    die "gl4es: cmake failed, see $out/gl4es-cmake.log"
  cmake --build "$bld" -j"${WEB_JOBS:-2}" >"$out/gl4es-build.log" 2>&1 ||
    die "gl4es: build failed, see $out/gl4es-build.log"
  [ -f "$lib" ] || die "gl4es: the build made no $lib"
}

# The lab's two programs (web/CMakeLists.txt) and the page around them.
build_lab() {
  local bld=$out/lab-build
  [ -f "$inih_dir/ini.c" ] || die "inih source '$inih_dir/ini.c' is missing: expected the vendored inih-r55 (set SL_VENDOR to its folder)"
  emcmake cmake -S "$here/web" -B "$bld" -DCMAKE_BUILD_TYPE=Release \
    -DGL4ES_DIR="$out/gl4es-src" -DINIH_DIR="$inih_dir" >"$out/lab-cmake.log" 2>&1 ||
    die "lab: cmake failed, see $out/lab-cmake.log"
  cmake --build "$bld" -j"${WEB_JOBS:-2}" >"$out/lab-build.log" 2>&1 ||
    { tail -n 30 "$out/lab-build.log" >&2; die "lab: build failed, see $out/lab-build.log"; }
  local prog
  for prog in shading-lab shading-render gl4es-check; do
    cp "$bld/$prog.js" "$bld/$prog.wasm" "$out"/
  done
  cp "$here"/web/index.html "$here"/web/render.html "$out"/
  # The scenes, tours and exercises, one file for the page to fetch: the
  # lab finds them at the paths it has natively (tours/lecture10.ini).
  (cd "$here" && node -e '
    const fs = require("fs"), path = require("path"), out = {};
    const walk = (d) => { for (const n of fs.readdirSync(d).sort()) {
      const p = path.join(d, n);
      if (fs.statSync(p).isDirectory()) walk(p); else if (n.endsWith(".ini")) out[p] = fs.readFileSync(p, "utf8");
    } };
    ["scenes", "tours", "exercises"].forEach(walk);
    fs.writeFileSync(process.argv[1], JSON.stringify(out));' "$out/data.json")
}

need_build() {
  [ -f "$out/shading-render.wasm" ] || die "$out has no build: run scripts/web.sh first"
  [ -x "$chromium" ] || die "no browser at $chromium: run scripts/web.sh first (it installs chromium-headless-shell), or set CHROMIUM"
}

case ${1:-} in
  "") install_missing; mkdir -p "$out"; build_gl4es; build_lab ;;
  --run)
    shift
    [ "${1:-}" = -- ] || die "--run: expected -- ARGS..." 2
    need_build
    exec node "$here/web/run.js" "$@" ;;
  --serve)
    port=${2:-8080}
    [[ $port =~ ^[0-9]+$ ]] && [ "$port" -ge 1 ] && [ "$port" -le 65535 ] ||
      die "--serve '$port': expected a port number, 1-65535" 2
    need_build
    exec node "$here/web/run.js" --serve "$port" ;;
  --check-gl4es)
    [ $# -eq 1 ] || die "--check-gl4es takes no arguments" 2
    need_build
    exec node "$here/web/run.js" --prog gl4es-check -- ;;
  --render)
    [ $# -ge 3 ] && [ "$3" = -- ] || die "--render: expected OUT.png -- ARGS..." 2
    png=$2
    shift 3
    need_build
    exec node "$here/web/run.js" -- "$@" -o "$png" ;;
  *) die "unknown argument '$1': expected nothing, --serve [PORT], --render OUT.png -- ARGS..., --run -- ARGS... or --check-gl4es" 2 ;;
esac
