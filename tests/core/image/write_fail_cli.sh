#!/usr/bin/env bash
# The writer's OS steps failing under a real program: shading-render -o
# with SHADING_OS_FAIL=open, write, fsync, rename (os/file.h) in turn.
#   write_fail_cli.sh RENDER
# Each must exit 1 with one line on stderr naming the file, keep an existing
# target byte for byte, create no new one and leave no temporary file.
set -u
render=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shading-writefail.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for step in open write fsync rename; do
  d=$tmp/$step
  mkdir -p "$d"
  echo "precious old content" >"$d/keep.png"
  for name in keep.png new.png; do
    SHADING_OS_FAIL=$step "$render" --depth 1 --size 32x32 -o "$d/$name" >"$d/out" 2>"$d/err"
    st=$?
    [ "$st" -eq 1 ] || fail "$step, $name: exit $st, expected 1 ($(cat "$d/err"))"
    [ "$(wc -l <"$d/err")" -eq 1 ] || fail "$step, $name: expected one line on stderr, got: $(cat "$d/err")"
    grep -q "cannot write '$d/$name'" "$d/err" || fail "$step, $name: the message names no file: $(cat "$d/err")"
  done
  [ "$(cat "$d/keep.png")" = "precious old content" ] || fail "$step: the existing target was changed"
  [ "$(ls "$d" | grep -v '^out$\|^err$' | tr '\n' ' ')" = "keep.png " ] ||
    fail "$step: left behind: $(ls "$d" | tr '\n' ' ')"
  echo "$step: exit 1, $(cat "$d/err")"
done
# Without the fault the same command writes: the failures above are the faults'.
"$render" --depth 1 --size 32x32 -o "$tmp/open/keep.png" || fail "without a fault the write failed"
[ "$(head -c 4 "$tmp/open/keep.png" | tail -c 3)" = PNG ] || fail "without a fault no PNG was written"
echo "PASS every OS step's failure keeps the target and leaves no temporary file"
