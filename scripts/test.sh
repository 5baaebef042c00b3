#!/usr/bin/env bash
# The README's second command: set everything up, build, run every test.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
build=${BUILD_DIR:-$here/build}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
