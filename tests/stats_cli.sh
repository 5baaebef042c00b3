#!/usr/bin/env bash
# shading-render --stats says what was drawn, named so nobody is confused:
#   stats_cli.sh RENDER CASE
set -u
render=$1 case=$2
fail() { echo "FAIL $case: $*"; exit 1; }
val() { sed -n "s/^$1=//p" <<<"$out"; }
case $case in
  fan-counts)
    # The fan of slides 33-38 is 8 triangles on 10 vertices at any depth
    # (it reported the icosahedron's 20 and, after 3+++, 20480).
    for keys in "" "3+++"; do
      out=$("$render" --scene fan --size 32x32 --stats ${keys:+--keys "$keys"}) || fail "exit $?"
      [ "$(val triangles)" = 8 ] || fail "keys '$keys': triangles=$(val triangles), expected 8"
      [ "$(val vertices)" = 10 ] || fail "keys '$keys': vertices=$(val vertices), expected 10"
      [ "$(val gl_vertices)" = 10 ] || fail "keys '$keys': gl_vertices=$(val gl_vertices)"
      [ "$(val object)" = fan ] || fail "object=$(val object)"
      [ "$(val depth_drawn)" = 0 ] || fail "depth_drawn=$(val depth_drawn)"
    done ;;
  fan-per-pixel-modes)
    # No reference without the sphere: --mode error and reference are
    # refused as --error is (exit 2, one line naming the scene).
    for m in error reference; do
      err=$("$render" --scene fan --mode $m --size 32x32 --stats 2>&1 >/dev/null)
      rc=$?
      [ $rc -eq 2 ] || fail "--mode $m on the fan exited $rc, expected 2"
      [ "$(wc -l <<<"$err")" -eq 1 ] || fail "more than one line: $err"
      grep -q "fan" <<<"$err" || fail "the message does not name the scene: $err"
    done
    # The keys 4 and 5 are refused there as in the window (lab.c): the
    # state is unchanged, as for any key that changes nothing (- at depth
    # 0, x on the unlit fan), so --keys takes them and draws the fan (it
    # exited 2, while the window switched to an "error" of the plain fan).
    plain=$("$render" --scene fan --size 32x32 --stats) || fail "exit $?"
    for keys in 4 5 3m 45m; do
      out=$("$render" --scene fan --size 32x32 --stats --keys "$keys") ||
        fail "--keys $keys on the fan exited $?, expected 0"
      case $(val mode) in reference|error) fail "--keys $keys: mode=$(val mode)" ;; esac
    done
    out=$("$render" --scene fan --size 32x32 --stats --keys 45)
    [ "$(val hash)" = "$(sed -n 's/^hash=//p' <<<"$plain")" ] || fail "--keys 45 changed the fan"
    [ "$(val mode)" = flat ] || fail "--keys 45: mode=$(val mode), expected the fan's flat" ;;
  depth-drawn)
    # --depth 5 in flat mode: the state's depth is 5, the mesh drawn depth 0.
    out=$("$render" --depth 5 --size 32x32 --stats) || fail "exit $?"
    [ "$(val depth)" = 5 ] || fail "depth=$(val depth), expected the state's 5"
    [ "$(val depth_drawn)" = 0 ] || fail "depth_drawn=$(val depth_drawn), expected 0 in flat mode"
    out=$("$render" --mode subdivide --depth 5 --size 32x32 --stats) || fail "exit $?"
    [ "$(val depth_drawn)" = 5 ] || fail "subdivide: depth_drawn=$(val depth_drawn)" ;;
  compared)
    # The per-pixel views say which geometry they measure.
    out=$("$render" --mode error --size 32x32 --stats) || fail "exit $?"
    [ "$(val compared)" = subdivide ] || fail "compared=$(val compared), expected subdivide"
    out=$("$render" --keys 15 --size 32x32 --stats) || fail "exit $?"
    [ "$(val compared)" = flat ] || fail "after 1 5: compared=$(val compared), expected flat"
    out=$("$render" --mode flat --size 32x32 --stats) || fail "exit $?"
    [ -z "$(val compared)" ] || fail "a geometry mode printed compared=" ;;
  error-line-mode)
    # Line mode is measured filled, and the output says so: the same
    # figures as fill (it printed rmse=93, the background between edges).
    line=$("$render" --mode subdivide --depth 3 --polygon line --size 96x96 --error) || fail "exit $?"
    fill=$("$render" --mode subdivide --depth 3 --size 96x96 --error) || fail "exit $?"
    grep -q '^error_polygon=fill' <<<"$line" || fail "line mode does not say it measured fill"
    [ "$(sed -n 's/^rmse=//p' <<<"$line")" = "$(sed -n 's/^rmse=//p' <<<"$fill")" ] ||
      fail "line-mode rmse differs from fill: $(grep rmse= <<<"$line")"
    # The error view itself shows the filled heat map in line mode.
    a=$("$render" --mode error --polygon line --size 96x96 --stats | sed -n 's/^hash=//p')
    b=$("$render" --mode error --size 96x96 --stats | sed -n 's/^hash=//p')
    [ "$a" = "$b" ] || fail "the error view in line mode differs from fill" ;;
  light-angle)
    # --light-angle turns light 0 about y: a whole turn is the start, a
    # quarter turn another picture (the point light moves round).
    h() { "$render" --scene point --mode subdivide --depth 3 --size 64x64 --stats "$@" |
          sed -n 's/^hash=//p'; }
    base=$(h) full=$(h --light-angle 360) quarter=$(h --light-angle 90)
    [ "$base" = "$full" ] || fail "--light-angle 360 differs from none"
    [ "$base" != "$quarter" ] || fail "--light-angle 90 draws the same picture"
    err=$("$render" --light-angle x --stats 2>&1 >/dev/null); rc=$?
    [ $rc -eq 2 ] || fail "--light-angle x exited $rc, expected 2"
    grep -q "light-angle" <<<"$err" || fail "the message does not name the flag: $err" ;;
  *) fail "unknown case" ;;
esac
echo "ok $case"
