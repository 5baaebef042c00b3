#!/usr/bin/env bash
# Installs the Debian packages in scripts/packages.txt that are missing,
# then configures and builds into build/ (or $BUILD_DIR).  Idempotent: a
# second run installs nothing and rebuilds only what changed.
#   setup.sh                    everything, the tests included
#   setup.sh --only T1 T2 ...   only those targets (scripts/lab.sh: the two programs)
set -euo pipefail
targets=()
if [ "${1:-}" = --only ]; then
  shift
  [ $# -gt 0 ] || { echo "setup: --only needs target names, for example shading-lab" >&2; exit 2; }
  targets=("$@")
elif [ $# -gt 0 ]; then
  echo "setup: unknown argument '$1': expected nothing, or --only TARGET..." >&2
  exit 2
fi
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
build_type=${BUILD_TYPE:-Release}

mapfile -t wanted < <(grep -v '^\s*#' "$here/scripts/packages.txt" | awk 'NF {print $1}')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE="$build_type" ${CMAKE_ARGS:-} >/dev/null
if ((${#targets[@]})); then
  cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
else
  cmake --build "$build" -j"$(nproc)"
fi
