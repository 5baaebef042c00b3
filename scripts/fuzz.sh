#!/usr/bin/env bash
# Runs one libFuzzer target for a set time:  scripts/fuzz.sh TARGET SECONDS
#   TARGET: keys, cli, png, scene, tour or exercise (fuzz/fuzz_TARGET.c)
# Builds with clang (ASan + UBSan + libFuzzer) into build-fuzz/ (or
# $FUZZ_BUILD_DIR), starts from the seeds in fuzz/corpus/TARGET/ and keeps
# what it learns in build-fuzz/corpus/TARGET/ (not committed).  A crash is
# saved as build-fuzz/artifacts/TARGET/crash-*: fix it, then copy the file
# into fuzz/corpus/TARGET/ so that ctest (fuzz.replay.TARGET) replays it.
# One process (no -jobs, which would fork and log to ./fuzz-N.log): the
# machine is shared.  Exit 0 when it ran clean.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ $# -ne 2 ] || ! [[ $2 =~ ^[0-9]+$ ]] || [ "$2" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh keys|cli|png|scene|tour|exercise SECONDS" >&2
  exit 2
fi
target=$1 seconds=$2
if [ ! -f "$here/fuzz/fuzz_$target.c" ]; then
  echo "fuzz.sh: unknown target '$target': expected one of $(cd "$here/fuzz" && ls fuzz_*.c | sed 's/fuzz_//; s/\.c$//' | xargs)" >&2
  exit 2
fi
build=${FUZZ_BUILD_DIR:-$here/build-fuzz}
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
# Warnings stay on but not fatal: clang warns about things gcc does not,
# and that must not stop a fuzz run (the gcc build keeps -Werror).
CC=clang cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHADING_FUZZ=ON \
  -DSHADING_BUILD_TESTS=OFF -DSHADING_WERROR=OFF -DCMAKE_C_FLAGS="$flags" >/dev/null
cmake --build "$build" --target "fuzz_$target" -j2 >/dev/null
work="$build/corpus/$target" art="$build/artifacts/$target"
mkdir -p "$work" "$art"
# The replay driver and libFuzzer read the same files; a PNG target
# benefits from the PNG dictionary-like seeds, others from their own.
set +e
"$build/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=2048 \
  -max_len=65536 -timeout=10 -print_final_stats=1 -artifact_prefix="$art/" \
  "$work" "$here/fuzz/corpus/$target" 2>&1 | tee "$build/fuzz-$target.log" | grep -E '^(#[0-9]+.*(DONE|pulse)|stat::|==|SUMMARY|INFO: (Running|Seed))' 
status=${PIPESTATUS[0]}
set -e
ls "$art" 2>/dev/null | sed "s|^|fuzz.sh: finding: $art/|"
if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: $target found a problem (exit $status): see $build/fuzz-$target.log" >&2
  exit 1
fi
echo "fuzz.sh: $target ran clean for ${seconds}s"
