#!/usr/bin/env bash
# One golden test: render a state with shading-render, compare with its golden.
#   golden.sh RENDER CHECK GOLDEN_DIR OUT_DIR NAME [--expect-fail GOLDEN] -- ARGS...
set -u
render=$1 check=$2 golden_dir=$3 out_dir=$4 name=$5
shift 5
golden=$name expect=()
if [ "${1:-}" = "--expect-fail" ]; then
  golden=$2 expect=(--expect-fail)
  shift 2
fi
[ "${1:-}" = "--" ] && shift
mkdir -p "$out_dir"
actual="$out_dir/$name.png"
rm -f "$actual"
if ! "$render" "$@" -o "$actual"; then
  echo "FAIL $name: shading-render $* exited with $?"
  exit 1
fi
exec "$check" "$actual" "$golden_dir/$golden.png" "$out_dir" "${expect[@]}"
