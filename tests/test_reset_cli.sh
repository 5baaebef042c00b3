#!/usr/bin/env bash
# test_reset_cli.sh - r returns to the state the lab was opened in: the
# flags, or a saved state given as --scene, not the built-in default.
#   render FLAGS -o a.png  ==  render FLAGS --keys 'KEYS r' -o b.png
# byte for byte, after keys that change the mode, depth, rotation,
# polygon mode, light and material; and the built-in default's picture
# differs, so a reset to it would fail.
#   test_reset_cli.sh SHADING_RENDER OUTDIR
set -euo pipefail
render=$1 out=$2
rm -rf "$out"
mkdir -p "$out"
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

same() { # name keys flags...
  local name=$1 keys=$2
  shift 2
  local d=$out/$name
  mkdir -p "$d"
  "$render" "$@" -o "$d/opened.png" 2>"$d/err" || { fail "$name: $(cat "$d/err")"; return; }
  "$render" "$@" --keys "$keys" -o "$d/reset.png" 2>"$d/err" || { fail "$name: $(cat "$d/err")"; return; }
  "$render" --keys "$keys" -o "$d/default.png" 2>"$d/err" || { fail "$name: $(cat "$d/err")"; return; }
  if ! cmp -s "$d/opened.png" "$d/reset.png"; then
    fail "$name: --keys '$keys' after $* is not the opened picture"; return
  fi
  if cmp -s "$d/opened.png" "$d/default.png"; then
    fail "$name: the opened state draws the built-in default: the case shows nothing"; return
  fi
  echo "ok   $name"
}

# The flags of the new user's run.
same flags '1-<left>pltr' --mode subdivide --depth 3 --rotate 20,30
same flags-line '2++<up>Er' --scene highlight --mode interpolate --rotate 10,40 --polygon line
# A saved state, its [view] and a material changed by keys before saving.
"$render" --scene highlight --mode interpolate --rotate 10,40 --keys 'tt+' \
  -o "$out/saved.png" --save-state "$out/saved.ini" 2>"$out/err" || fail "save: $(cat "$out/err")"
same saved-state '3+<up>nnlr' --scene "$out/saved.ini"
if [ "$fails" -ne 0 ]; then
  echo "$fails failure(s)"
  exit 1
fi
echo "r returns to the opened state"
