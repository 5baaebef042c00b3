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
# A failure's page and images (golden_check) go when the case is run again,
# so a page left in OUT_DIR always belongs to the last run's failure.
[ ${#expect[@]} -eq 0 ] &&
  rm -f "$out_dir/$name.actual.png" "$out_dir/$name.expected.png" "$out_dir/$name.diff.png" \
    "$out_dir/$name.html"
stats="$out_dir/$name.stats"
if ! "$render" "$@" -o "$actual" --stats >"$stats"; then
  echo "FAIL $name: shading-render $* exited with $?"
  exit 1
fi
# Goldens hold one renderer's rounding: say so when this one is another
# (golden_images/PROVENANCE.txt is written by scripts/update-goldens.sh).
prov="$golden_dir/PROVENANCE.txt"
if [ -f "$prov" ]; then
  for key in backend renderer gl_version; do
    want=$(sed -n "s/^$key=//p" "$prov") got=$(sed -n "s/^$key=//p" "$stats")
    [ "$want" = "$got" ] ||
      echo "WARNING $name: $key is '$got' here, the goldens were made with '$want' ($prov)"
  done
else
  echo "WARNING $name: no $prov: the renderer the goldens were made with is unknown"
fi
exec "$check" "$actual" "$golden_dir/$golden.png" "$out_dir" "${expect[@]}"
