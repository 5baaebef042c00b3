#!/usr/bin/env bash
# check.sh - a file saved by an earlier lab still opens and draws the same
# picture (students keep their work across versions; make.sh says how the
# files were made):
#   check.sh RENDER GOLDEN_CHECK FILES OUT NAME KIND [--expect-fail] -- ARGS...
# KIND draw:  ARGS (run in FILES) draw FILES/NAME.png, as golden_check
#             judges goldens.  A state the lab wrote (state-*, window-*)
#             also saves again with every [section] key = value it held,
#             and the file saved again draws the same picture.
# KIND grade: ARGS print FILES/NAME.txt and exit with its exit= status.
# --expect-fail: a negative control, passes only when the check fails.
set -u
render=$1 check=$2 files=$3 out=$4 name=$5 kind=$6
shift 6
expect=0
[ "${1:-}" = "--expect-fail" ] && { expect=1; shift; }
[ "${1:-}" = "--" ] && shift
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$files" || exit 2

verdict() { # status message
  if [ "$expect" = 1 ]; then
    [ "$1" != 0 ] && { echo "ok $name: fails as it should: $2"; exit 0; }
    echo "FAIL $name: a negative control passed"; exit 1
  fi
  [ "$1" = 0 ] && { echo "ok $name"; exit 0; }
  echo "FAIL $name: $2"; exit 1
}

# The key = value lines of a state file, as "[section] key = value";
# [view] exercise is left out: a state names its exercise, but opening it
# does not show that exercise (state_file.h), so it is saved again only
# under --exercise.
pairs() {
  awk '/^[ \t]*[;#]/ || /^[ \t]*$/ {next} /^\[/ {sec = $0; next}
       !(sec == "[view]" && $1 == "exercise") {print sec " " $0}' "$1" | sort
}

case $kind in
draw)
  rm -f "$out/$name.png" "$out/$name.resaved.ini" "$out/$name.again.png"
  "$render" "$@" -o "$out/$name.png" 2>"$out/$name.err" ||
    verdict 1 "shading-render $* exited with $?: $(head -c 300 "$out/$name.err")"
  "$check" "$out/$name.png" "$files/$name.png" "$out" >"$out/$name.cmp" ||
    verdict 1 "$* no longer draws $name.png: $(cat "$out/$name.cmp")"
  file=""
  [ "${1:-}" = "--scene" ] && head -n 1 "$2" | grep -q '^; shading-lab state' && file=$2
  if [ -n "$file" ]; then
    shift 2 # the rest of ARGS hides the text of an overlay (make.sh)
    "$render" --scene "$file" --save-state "$out/$name.resaved.ini" 2>"$out/$name.err" ||
      verdict 1 "--scene $file --save-state exited with $?: $(head -c 300 "$out/$name.err")"
    lost=$(comm -23 <(pairs "$file") <(pairs "$out/$name.resaved.ini"))
    [ -z "$lost" ] || verdict 1 "$file saved again loses: $(echo "$lost" | head -n 3 | tr '\n' ';')"
    "$render" --scene "$out/$name.resaved.ini" "$@" -o "$out/$name.again.png" 2>"$out/$name.err" ||
      verdict 1 "the state saved again does not open: $(head -c 300 "$out/$name.err")"
    cmp -s "$out/$name.png" "$out/$name.again.png" ||
      verdict 1 "$file saved again draws another picture ($out/$name.again.png)"
  fi
  verdict 0 ""
  ;;
grade)
  rc=0
  "$render" "$@" >"$out/$name.txt" 2>&1 || rc=$?
  echo "exit=$rc" >>"$out/$name.txt"
  cmp -s "$out/$name.txt" "$files/$name.txt" ||
    verdict 1 "$* grades otherwise (- then, + now): $(diff "$files/$name.txt" "$out/$name.txt" | grep '^[<>]' | head -n 4 | tr '\n' ';')"
  verdict 0 ""
  ;;
*) echo "check.sh: kind '$kind' is unknown: expected draw or grade" >&2; exit 2 ;;
esac
