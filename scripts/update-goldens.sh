#!/usr/bin/env bash
# Regenerates golden images on purpose: scripts/update-goldens.sh [REGEX]
# renders every case of tests/golden_cases.txt whose name matches REGEX
# (all when omitted) into golden_images/, and records the renderer that
# made them in golden_images/PROVENANCE.txt.  Look at every changed PNG
# before committing it, and commit goldens on their own, saying why.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# BUILD_DIR: a configured and built tree to use as it is (else setup.sh
# builds build/); GOLDEN_OUT: where to write (else golden_images/).
if [ -n "${BUILD_DIR:-}" ]; then build=$BUILD_DIR; else "$here/scripts/setup.sh" >/dev/null; build=$here/build; fi
out=${GOLDEN_OUT:-$here/golden_images}
pattern=${1:-.}
# The case table is parsed by CMake's one parser (tests/CMakeLists.txt,
# sl_foreach_case), which writes the positive cases to golden_cases.tsv:
# the name, then each argument, separated by tabs.
cases="$build/golden_cases.tsv"
[ -s "$cases" ] || { echo "update-goldens.sh: no $cases: configure the build first" >&2; exit 1; }
n=0
while IFS=$'\t' read -ra fields; do
  name=${fields[0]}
  printf '%s' "$name" | grep -Eq -- "$pattern" || continue
  "$build/shading-render" "${fields[@]:1}" -o "$out/$name.png"
  echo "golden: $name"
  n=$((n + 1))
done < "$cases"
"$build/shading-render" --stats | grep -E '^(backend|renderer|gl_version)=' > "$out/PROVENANCE.txt"
echo "updated $n golden(s); renderer: $(grep renderer= "$out/PROVENANCE.txt")"
