#!/usr/bin/env bash
# Regenerates golden images on purpose: scripts/update-goldens.sh [REGEX]
# renders every case of tests/golden_cases.txt whose name matches REGEX
# (all when omitted) into golden_images/, and records the renderer that
# made them in golden_images/PROVENANCE.txt.  Look at every changed PNG
# before committing it, and commit goldens on their own, saying why.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh" >/dev/null
build=${BUILD_DIR:-$here/build}
pattern=${1:-.}
n=0
while IFS= read -r line; do
  case "$line" in ''|'#'*|'!'*) continue ;; esac
  name=$(printf '%s' "${line%%|*}" | xargs)
  args=${line#*|}
  printf '%s' "$name" | grep -Eq -- "$pattern" || continue
  # Split on blanks only: no shell meaning for <down> and friends.
  read -ra argv <<< "$args"
  "$build/shading-render" "${argv[@]}" -o "$here/golden_images/$name.png"
  echo "golden: $name"
  n=$((n + 1))
done < "$here/tests/golden_cases.txt"
"$build/shading-render" --stats | grep -E '^(backend|renderer|gl_version)=' \
  > "$here/golden_images/PROVENANCE.txt"
echo "updated $n golden(s); renderer: $(grep renderer= "$here/golden_images/PROVENANCE.txt")"
