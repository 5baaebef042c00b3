#!/usr/bin/env bash
# shading-render's command-line contract: --stats counts for every depth
# 0-8, exit codes 0/1/2 with a one-line message, no clobbered output on
# failure, -o - and -o through a symlink or into a FIFO, and golden_check's
# failure page.  Everything is written inside one mktemp directory.
#   render_cli.sh SHADING_RENDER CASE [GOLDEN_CHECK]
set -u
render=$1 case=$2 check=${3:-}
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
  [ $rc -eq 2 ] || fail "directory target exited $rc, expected 2 (bad input)"
  "$render" --mode bogus -o "$tmp/keep.png" 2>/dev/null; rc=$?
  [ $rc -eq 2 ] || fail "bad mode exited $rc, expected 2"
  [ "$(cat "$tmp/keep.png")" = precious ] || fail "a failed run touched the existing output"
  [ -z "$(ls "$tmp" | grep -v -e '^keep.png$' -e '^dir.png$' -e '^err$')" ] || fail "left files: $(ls "$tmp")"
  "$render" --mode flat -o "$tmp/keep.png" || fail "a good run exited $?"
  head -c 8 "$tmp/keep.png" | od -An -c | grep -q 'P   N   G' || fail "output is not a PNG"
  echo "runtime failures exit 1; existing output kept" ;;
help)
  "$render" --help >"$tmp/help" || fail "--help exited $?"
  grep -q -- "--keys" "$tmp/help" || fail "--help lacks --keys"
  # Every named key the --keys error lists is in --help too.
  "$render" --keys '<nosuchkey>' --stats 2>"$tmp/err" >/dev/null
  names=$(grep -o '<[a-z-]*>' "$tmp/err" | grep -v '^<nosuchkey>$')
  [ -n "$names" ] || fail "the --keys error lists no named keys: $(cat "$tmp/err")"
  for k in $names; do
    grep -qF -- "$k" "$tmp/help" || fail "--help lacks the key $k (the --keys error lists it)"
  done
  "$render" --version | grep -Eq '^shading-render [0-9]+\.[0-9]+' || fail "--version"
  echo "help and version ok" ;;
stdout)
  # -o - writes the PNG to standard output, byte for byte what -o FILE
  # writes, through a file and through a pipe; no file named "-" appears.
  cd "$tmp" || fail "cd $tmp"
  args=(--mode subdivide --depth 2 --rotate 20,30 --size 48x32)
  "$render" "${args[@]}" -o ref.png || fail "-o ref.png exited $?"
  "$render" "${args[@]}" -o - >stdout.png 2>err || fail "-o - exited $?: $(cat err)"
  [ ! -s err ] || fail "-o - printed on stderr: $(cat err)"
  cmp -s ref.png stdout.png || fail "-o - wrote other bytes than -o ref.png"
  "$render" "${args[@]}" -o - | cat >piped.png
  [ "${PIPESTATUS[0]}" -eq 0 ] || fail "-o - into a pipe exited ${PIPESTATUS[0]}"
  cmp -s ref.png piped.png || fail "-o - into a pipe wrote other bytes than -o ref.png"
  head -c 8 stdout.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a' || fail "not a PNG signature"
  tail -c 8 stdout.png | od -An -c | grep -q 'I   E   N   D' || fail "the PNG does not end with IEND"
  [ ! -e ./- ] || fail "-o - created a file named '-'"
  "$render" "${args[@]}" -o UPPER.PNG || fail "-o UPPER.PNG exited $? (the suffix is case-insensitive)"
  cmp -s ref.png UPPER.PNG || fail "-o UPPER.PNG wrote other bytes"
  echo "-o - wrote the same PNG as -o FILE, to a file and to a pipe" ;;
links)
  # -o through a symlink writes its target (which need not exist yet) and
  # leaves the link a link; -o into a FIFO writes into it in place.
  cd "$tmp" || fail "cd $tmp"
  args=(--mode flat --rotate 10,20 --size 40x40)
  "$render" "${args[@]}" -o ref.png || fail "-o ref.png exited $?"
  mkdir sub
  ln -s sub/real.png link.png
  for round in dangling existing; do
    "$render" "${args[@]}" -o link.png || fail "$round link: exited $?"
    [ -L link.png ] || fail "$round link: link.png is no longer a symlink"
    [ "$(readlink link.png)" = sub/real.png ] || fail "$round link: the link changed"
    cmp -s ref.png sub/real.png || fail "$round link: sub/real.png is not the image"
    [ "$(ls sub)" = real.png ] || fail "$round link: left in sub: $(ls sub)"
    [ "$(ls | tr '\n' ' ')" = "link.png ref.png sub " ] || fail "$round link: left: $(ls)"
  done
  mkfifo pipe.png
  timeout 60 cat pipe.png >fromfifo.bin &
  reader=$!
  timeout 60 "$render" "${args[@]}" -o pipe.png || fail "-o FIFO exited $?"
  wait "$reader" || fail "the FIFO's reader exited $?"
  [ -p pipe.png ] || fail "pipe.png is no longer a FIFO"
  cmp -s ref.png fromfifo.bin || fail "the FIFO's reader got other bytes than -o ref.png"
  # A FIFO needs no .png in its name (nor does /dev/stdout): there is no
  # file whose name could say another format.
  mkfifo pipe
  timeout 60 cat pipe >fromfifo2.bin &
  reader=$!
  timeout 60 "$render" "${args[@]}" -o pipe || fail "-o FIFO without .png exited $?"
  wait "$reader" || fail "the second FIFO's reader exited $?"
  cmp -s ref.png fromfifo2.bin || fail "the FIFO without .png got other bytes than -o ref.png"
  echo "-o through a symlink (dangling, then existing) and into a FIFO" ;;
golden-page)
  # A failed comparison leaves a page beside its PNGs: the three images,
  # linked relative to the page, and the figures; golden_check prints it.
  [ -n "$check" ] || fail "usage: render_cli.sh RENDER golden-page GOLDEN_CHECK"
  "$render" --mode flat --size 64x64 -o "$tmp/a.png" || fail "render a: $?"
  "$render" --mode flat --size 64x64 --rotate 0,25 -o "$tmp/g.png" || fail "render g: $?"
  "$check" "$tmp/a.png" "$tmp/g.png" "$tmp/out" >"$tmp/log"; rc=$?
  cat "$tmp/log"
  [ $rc -eq 1 ] || fail "golden_check exited $rc on different images, expected 1"
  page=$tmp/out/g.html
  grep -qF "page:     $page" "$tmp/log" || fail "golden_check did not print the page's path"
  [ -f "$page" ] || fail "no $page"
  for img in g.expected.png g.actual.png g.diff.png; do
    [ -f "$tmp/out/$img" ] || fail "no $img beside the page"
    grep -qF "<img src=\"$img\"" "$page" || fail "the page does not show $img"
  done
  figs=$(sed -n 's/^FAIL g: //p' "$tmp/log")
  max=$(sed -n 's/.*max=\([0-9]*\).*/\1/p' <<<"$figs")
  rmse=$(sed -n 's/.*rmse=\([0-9.]*\).*/\1/p' <<<"$figs")
  bad=$(sed -n 's/.*bad_pixels=\([0-9]*\).*/\1/p' <<<"$figs")
  [ -n "$max" ] && [ -n "$rmse" ] && [ -n "$bad" ] || fail "no figures in: $figs"
  grep -q "<th>max</th><td>$max " "$page" || fail "the page lacks max $max"
  grep -q "<th>RMSE</th><td>$rmse " "$page" || fail "the page lacks RMSE $rmse"
  grep -q "<th>bad pixels</th><td>$bad " "$page" || fail "the page lacks bad pixels $bad"
  grep -q "<th>verdict</th><td>fail</td>" "$page" || fail "the page lacks the verdict"
  # Same images: no page.
  "$check" "$tmp/a.png" "$tmp/a.png" "$tmp/same" >/dev/null || fail "golden_check a a exited $?"
  [ ! -e "$tmp/same" ] || fail "a passing comparison wrote $(ls "$tmp/same")"
  echo "failure page $page: images and figures" ;;
*) fail "unknown case $case" ;;
esac
