#!/usr/bin/env bash
# shading-render's command-line contract (issue 2): --stats counts for
# every depth 0-8, exit codes 0/1/2 with a one-line message, and no
# clobbered output on failure.  Usage: render_cli.sh SHADING_RENDER CASE
set -u
render=$1 case=$2
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

case $case in
counts)
  for d in 0 1 2 3 4 5 6 7 8; do
    out=$("$render" --mode subdivide --depth "$d" --stats --size 64x64) || fail "depth $d exited $?"
    tris=$(sed -n 's/^triangles=//p' <<<"$out")
    verts=$(sed -n 's/^vertices=//p' <<<"$out")
    want_t=$((20 * 4 ** d)) want_v=$((10 * 4 ** d + 2))
    [ "$tris" = "$want_t" ] || fail "depth $d: triangles=$tris, expected $want_t"
    [ "$verts" = "$want_v" ] || fail "depth $d: vertices=$verts, expected $want_v"
    for key in mode depth build_ms render_ms; do
      grep -q "^$key=" <<<"$out" || fail "depth $d: no $key= line"
    done
    echo "depth $d: triangles=$tris vertices=$verts"
  done ;;
usage)
  # Bad usage: exit 2, one line on stderr naming the value.
  check2() {
    local want=$1; shift
    "$render" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$?
    [ $rc -eq 2 ] || fail "$* exited $rc, expected 2"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$*: stderr is not one line: $(cat "$tmp/err")"
    grep -qF -- "$want" "$tmp/err" || fail "$*: message lacks '$want': $(cat "$tmp/err")"
    echo "exit 2: $(cat "$tmp/err")"
  }
  check2 "--depth '11'" --depth 11 --stats
  check2 "--mode 'gouraud'" --mode gouraud --stats
  check2 "unknown option '--bogus'" --bogus
  check2 "nothing to do" --mode flat
  check2 "--size '0x0'" --size 0x0 --stats ;;
runtime)
  # A runtime failure exits 1 and leaves an existing file untouched.
  echo "precious" >"$tmp/keep.png"
  mkdir "$tmp/dir.png"
  "$render" --mode flat -o "$tmp/missing/x.png" 2>"$tmp/err"; rc=$?
  [ $rc -eq 1 ] || fail "missing directory exited $rc, expected 1"
  grep -q "missing/x.png" "$tmp/err" || fail "message lacks the path: $(cat "$tmp/err")"
  "$render" --mode flat -o "$tmp/dir.png" 2>"$tmp/err"; rc=$?
  [ $rc -eq 1 ] || fail "directory target exited $rc, expected 1"
  "$render" --mode bogus -o "$tmp/keep.png" 2>/dev/null; rc=$?
  [ $rc -eq 2 ] || fail "bad mode exited $rc, expected 2"
  [ "$(cat "$tmp/keep.png")" = precious ] || fail "a failed run touched the existing output"
  [ -z "$(ls "$tmp" | grep -v -e '^keep.png$' -e '^dir.png$' -e '^err$')" ] || fail "left files: $(ls "$tmp")"
  "$render" --mode flat -o "$tmp/keep.png" || fail "a good run exited $?"
  head -c 8 "$tmp/keep.png" | od -An -c | grep -q 'P   N   G' || fail "output is not a PNG"
  echo "runtime failures exit 1; existing output kept" ;;
help)
  "$render" --help | grep -q -- "--keys" || fail "--help lacks --keys"
  "$render" --version | grep -Eq '^shading-render [0-9]+\.[0-9]+' || fail "--version"
  echo "help and version ok" ;;
*) fail "unknown case $case" ;;
esac
