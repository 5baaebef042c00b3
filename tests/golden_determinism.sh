#!/usr/bin/env bash
# One golden case under several llvmpipe configurations:
#   golden_determinism.sh GOLDEN_SH RENDER CHECK GOLDEN_DIR OUT_DIR NAME [--expect-fail G] -- ARGS
# Runs tests/golden.sh as it is, once per configuration: the default, then
# LP_NUM_THREADS=1, LP_NUM_THREADS=8 and LP_NATIVE_VECTOR_WIDTH=128.  Every
# run counts and none is repeated: a case that passes in some and fails in
# others is reported as FLAKY (naming which) and fails; a verdict that
# changes (exact in one, drift in another) is reported as well.
set -u
golden_sh=$1 render=$2 check=$3 golden_dir=$4 out_dir=$5 name=$6
shift 6
configs=("default" "LP_NUM_THREADS=1" "LP_NUM_THREADS=8" "LP_NATIVE_VECTOR_WIDTH=128")
passed=() failed=() verdicts=()
for cfg in "${configs[@]}"; do
  dir="$out_dir/${cfg//[=]/-}"
  if [ "$cfg" = default ]; then
    out=$(env -u LP_NUM_THREADS -u LP_NATIVE_VECTOR_WIDTH "$golden_sh" "$render" "$check" "$golden_dir" "$dir" "$name" "$@" 2>&1)
  else
    out=$(env -u LP_NUM_THREADS -u LP_NATIVE_VECTOR_WIDTH "$cfg" "$golden_sh" "$render" "$check" "$golden_dir" "$dir" "$name" "$@" 2>&1)
  fi
  rc=$?
  printf '%s\n' "$out" | sed "s/^/[$cfg] /"
  verdict=$(printf '%s\n' "$out" | grep -Eo '^(exact|drift|FAIL)' | head -1)
  verdicts+=("$cfg:${verdict:-none}")
  if [ $rc -eq 0 ]; then passed+=("$cfg"); else failed+=("$cfg"); fi
done
if [ ${#passed[@]} -gt 0 ] && [ ${#failed[@]} -gt 0 ]; then
  echo "FLAKY $name: passes with ${passed[*]}; fails with ${failed[*]} (no retries: every run counts)"
  exit 1
fi
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAIL $name: fails in every configuration"
  exit 1
fi
uniq=$(printf '%s\n' "${verdicts[@]}" | cut -d: -f2 | sort -u | wc -l)
if [ "$uniq" -gt 1 ]; then
  echo "VARIES $name: passes everywhere, but the verdict changes: ${verdicts[*]}"
else
  echo "stable $name: ${verdicts[*]}"
fi
