#!/usr/bin/env bash
# The benchmark's one command: speed against error (docs/bench.md).
#
#   scripts/bench.sh [--quick] [OUT_DIR]   build, then run shading-bench into
#                                          OUT_DIR (default out/bench): the CSV,
#                                          the Markdown table and the Pareto plot
#   scripts/bench.sh --targets [OUT_DIR]   the targets and the adaptive mesh's
#                                          curve only, at 512² (a few minutes, no
#                                          plot): for checking a change to them
#   scripts/bench.sh --docs                a full run, then copy its results to
#                                          docs/bench/ and docs/images/ (commit them)
#   scripts/bench.sh --check BENCH DIR     ctest's smoke test: BENCH --quick --out DIR
#                                          must finish and write the documented columns
#
# A full run takes about 20 minutes on two cores and measures frame times:
# run it when the machine is otherwise quiet (uptime; the run records the
# load average at its start and end).  Progress goes to stderr.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
columns="method,shading,depth,size,triangles,vertices,build_ms,frame_ms,tris_per_s,radial_err,normal_err_deg,rmse,interior_max,silhouette_px"

if [ "${1:-}" = "--check" ]; then
  [ $# -eq 3 ] || { echo "bench.sh: --check needs BENCH and DIR" >&2; exit 2; }
  bench=$2 dir=$3
  rm -rf "$dir"
  "$bench" --quick --out "$dir" >/dev/null 2>"$dir.log" || { cat "$dir.log" >&2; exit 1; }
  header=$(head -n 1 "$dir/speed-vs-error.csv")
  IFS=, read -ra want <<< "$columns"
  for c in "${want[@]}"; do
    case ",$header," in *",$c,"*) ;; *) echo "bench.sh: column '$c' missing from $dir/speed-vs-error.csv" >&2; exit 1 ;; esac
  done
  rows=$(($(wc -l < "$dir/speed-vs-error.csv") - 1))
  [ "$rows" -ge 40 ] || { echo "bench.sh: only $rows rows in $dir/speed-vs-error.csv, expected >= 40" >&2; exit 1; }
  [ -s "$dir/speed-vs-error.png" ] || { echo "bench.sh: no plot $dir/speed-vs-error.png" >&2; exit 1; }
  grep -q '^## Targets' "$dir/speed-vs-error.md" || { echo "bench.sh: no targets in $dir/speed-vs-error.md" >&2; exit 1; }
  echo "bench.sh: $rows rows with the documented columns, the table and the plot"
  exit 0
fi

docs=0 args=()
out=""
for a in "$@"; do
  case "$a" in
    --docs) docs=1 ;;
    --quick) args+=(--quick) ;;
    --targets) args+=(--targets) ;;
    -*) echo "bench.sh: unknown option '$a': expected --quick, --targets, --docs or OUT_DIR" >&2; exit 2 ;;
    *) out=$a ;;
  esac
done
if [ "$docs" -eq 1 ] && [[ " ${args[*]:-} " == *" --"[qt]* ]]; then
  echo "bench.sh: --docs copies a full run: not with --quick or --targets" >&2; exit 2
fi
out=${out:-$here/out/bench}
"$here/scripts/setup.sh" >/dev/null
build=${BUILD_DIR:-$here/build}
mkdir -p "$out"
"$build/shading-bench" "${args[@]}" --out "$out" > "$out/stdout.md"
echo "bench.sh: wrote $out/speed-vs-error.csv, .md and .png (load average now: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown))"
if [ "$docs" -eq 1 ]; then
  mkdir -p "$here/docs/bench" "$here/docs/images"
  cp "$out/speed-vs-error.csv" "$out/speed-vs-error.md" "$here/docs/bench/"
  cp "$out/speed-vs-error.png" "$here/docs/images/"
  echo "bench.sh: copied to docs/bench/ and docs/images/speed-vs-error.png"
fi
