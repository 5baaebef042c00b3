#!/usr/bin/env bash
# One Wine test of shading-lab.exe (scripts/windows.sh builds it and runs
# these, ctest -L wine).
#   wine_test.sh CASE LAB EXE PNGEQ SOURCE_DIR
#
# Each case starts its own Xvfb on a free display, runs the Linux
# shading-lab and then shading-lab.exe under Wine with the same flags,
# types the same keys into each with xdotool, and compares what they did:
# the PNG saved with s (every pixel equal, tests/wine/pngeq.c), the INI
# beside it (every byte), the --trace lines, the exit status.  Wine's
# opengl32 hands the GL calls to the host's Mesa, so the two pictures come
# from the same rasterizer and must not differ at all.  WINEPREFIX is the
# prefix scripts/windows.sh made; whatever happens the trap kills the
# programs and the X server and removes the scratch directory.
set -u
case_name=$1 lab=$2 exe=$3 pngeq=$4 src=$5
SIZE=240x200
START_WAIT=90 # seconds to a frame: Wine's first start in a prefix is slow
. "$src/tests/window/xvfb.sh"
sl_harness "wine.$case_name" shading-wine Xvfb xdotool wine
export WINEDEBUG=-all
sl_start_xvfb 170 199 1024x768x24 "$tmp" ||
  fail "no free X display from :170 to :199 (Xvfb said: $(tail -n 1 "$tmp/xvfb.log"))"
# The Windows side's name for a Unix path: Wine maps / to drive Z:.
winpath() { printf 'Z:%s' "$(printf '%s' "$1" | tr / '\\')"; }

frames() { grep -c '^frame ' "$1" 2>/dev/null || true; }

# run_lab WHO DIR ARGS...: starts the Linux lab (WHO=lin), the exe under
# Wine (WHO=win) or the exe from cmd with DISPLAY removed from its Windows
# environment (WHO=win-nodisplay: DIR must hold shading-lab.exe) in DIR,
# output in DIR/out and DIR/err, and waits for its first frame and window.
run_lab() {
  local who=$1 dir=$2 i
  shift 2
  mkdir -p "$dir"
  out=$dir/out
  case $who in
    lin) (cd "$dir" && exec "$lab" --no-hud --trace --size "$SIZE" "$@") >"$out" 2>"$dir/err" & ;;
    win) (cd "$dir" && exec wine "$exe" --no-hud --trace --size "$SIZE" "$@") >"$out" 2>"$dir/err" & ;;
    win-nodisplay)
      (cd "$dir" && exec wine cmd /c "set DISPLAY=&& shading-lab.exe --no-hud --trace --size $SIZE $*") \
        >"$out" 2>"$dir/err" & ;;
  esac
  lpid=$!
  for i in $(seq $((START_WAIT * 20))); do
    [ "$(frames "$out")" -ge 1 ] && break
    kill -0 "$lpid" 2>/dev/null || fail "$who: shading-lab exited at start: $(tail -n 2 "$dir/err")"
    sleep 0.05
  done
  [ "$(frames "$out")" -ge 1 ] || fail "$who: shading-lab drew no frame within $START_WAIT s"
  wid=""
  for i in $(seq 100); do
    wid=$(xdotool search --onlyvisible --name '^shading-lab' 2>/dev/null | head -n 1)
    [ -n "$wid" ] && break
    sleep 0.05
  done
  [ -n "$wid" ] || fail "$who: no shading-lab window found"
  xdotool windowmove --sync "$wid" 0 0 >/dev/null 2>&1 || xdotool windowmove "$wid" 0 0
  xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
  sent=0
}

# keys NAME...: types xdotool key names and waits for the frame after the last.
keys() {
  local i
  xdotool key --clearmodifiers --delay 30 "$@" || fail "xdotool could not type $*"
  sent=$((sent + $#))
  for i in $(seq $((START_WAIT * 20))); do
    if [ "$(grep -c '^key ' "$out")" -ge "$sent" ] &&
       grep '^frame ' "$out" | tail -n 1 | grep -q "keys=$sent "; then
      return 0
    fi
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited while waiting for key $sent"
    sleep 0.05
  done
  fail "no frame drawn after $sent keys within $START_WAIT s"
}

# quit: q, then the exit status must be 0.
quit() {
  local i st
  xdotool key --clearmodifiers q || fail "xdotool could not type q"
  for i in $(seq $((START_WAIT * 20))); do
    kill -0 "$lpid" 2>/dev/null || break
    sleep 0.05
  done
  kill -0 "$lpid" 2>/dev/null && fail "shading-lab still runs $START_WAIT s after q"
  wait "$lpid"
  st=$?
  lpid=""
  [ "$st" -eq 0 ] || fail "q: shading-lab exited with $st, expected 0"
}

# The trace's key lines, in order, and the last frame's line (the state
# after them), without what differs between two runs of one build: how
# many frames were drawn (Wine may take two keys before it draws) and the
# time taken, the meshes built for frames one drew and the other skipped;
# and without Windows' line ends (stdout is a text stream
# there: "\r\n").
trace_of() {
  tr -d '\r' <"$1" | grep '^key '
  tr -d '\r' <"$1" | grep '^frame ' | tail -n 1 | sed -E 's/^frame [0-9]+ /frame /; s/ picture_ms=[0-9.]+//; s/ mesh_builds=[0-9]+//'
}

# same_save NAME LIN_DIR WIN_DIR SHOT: the shot SHOT (lab-0001) of both runs.
same_save() {
  local name=$1 l=$2 w=$3 shot=${4:-lab-0001}
  [ -s "$l/$shot.png" ] || fail "$name: the Linux lab wrote no $shot.png"
  [ -s "$w/$shot.png" ] || fail "$name: the exe wrote no $shot.png ($(cat "$w/err"))"
  "$pngeq" "$l/$shot.png" "$w/$shot.png" >"$tmp/eq.txt" ||
    fail "$name: the pictures differ: $(cat "$tmp/eq.txt")"
  cmp -s "$l/$shot.ini" "$w/$shot.ini" ||
    fail "$name: the INI files differ: $(diff "$l/$shot.ini" "$w/$shot.ini" | head -n 4 | tr '\n' ' ')"
  echo "$name: $(cat "$tmp/eq.txt"), INI equal"
}

# both NAME "FLAGS" KEYS...: the same flags and keys, then s and q, in each.
both() {
  local name=$1 flags=$2 who
  shift 2
  for who in lin win; do
    # shellcheck disable=SC2086 # FLAGS is a word list
    run_lab "$who" "$tmp/$name.$who" $flags
    [ $# -gt 0 ] && keys "$@"
    keys s
    quit
  done
  same_save "$name" "$tmp/$name.lin" "$tmp/$name.win"
}

case $case_name in
  pictures)
    # Modes, light frames, the camera, line mode and the draw paths, the
    # compare sheet, the per-pixel views: each saved with s by both builds.
    both flat "--mode flat --rotate 20,30"
    both interpolate "--mode interpolate --rotate 20,30 --draw dlist"
    both subdivide-vbo "--mode subdivide --depth 3 --rotate 20,30 --draw vbo"
    both line "--mode subdivide --polygon line --rotate 20,30 --draw arrays"
    both reference "--mode reference --scene spot --rotate 20,30"
    both error "--mode error --scene highlight --rotate 20,30"
    both light-eye "--scene point --light-frame eye --orbit 30,20 --mode interpolate"
    both light-model "--scene point --light-frame model --rotate 40,10 --mode subdivide"
    both perspective "--camera perspective --orbit 30,20 --scene two-lights --mode subdivide"
    both compare "--compare --rotate 20,30"
    both exercise "--exercise $src/exercises/lecture10.ini --step 2"
    ;;
  keys-trace)
    # The same keys typed, and the same keys given with --keys: the traces
    # (keys, modes, depths, sizes) and the pictures equal.
    both typed "--rotate 20,30" 3 plus p Left Up c c m
    [ "$(trace_of "$tmp/typed.lin/out")" = "$(trace_of "$tmp/typed.win/out")" ] ||
      fail "the traces differ: $(diff <(trace_of "$tmp/typed.lin/out") <(trace_of "$tmp/typed.win/out") | head -n 6 | tr '\n' ' ')"
    echo "typed: $(trace_of "$tmp/typed.win/out" | wc -l) trace lines equal"
    both flag-keys "--rotate 20,30 --keys 3+p<left>L"
    [ "$(trace_of "$tmp/flag-keys.lin/out")" = "$(trace_of "$tmp/flag-keys.win/out")" ] ||
      fail "the --keys traces differ: $(diff <(trace_of "$tmp/flag-keys.lin/out") <(trace_of "$tmp/flag-keys.win/out") | head -n 6 | tr '\n' ' ')"
    echo "flag-keys: traces equal"
    ;;
  paths)
    # The tour and the exercises copied into a folder with a space and a
    # letter past ASCII (a student's user folder), opened by Windows paths:
    # Z:\...\my course é\tours\lecture10.ini, backslashes all through;
    # step 18's scene is a file beside the tour (scenes/coloured-light.ini),
    # found from the tour's own folder.  (The exe's argv and fopen are in
    # the ANSI code page: é is in every Western one, not every letter is.)
    course="$tmp/my course é"
    mkdir -p "$course"
    cp -r "$src/tours" "$src/exercises" "$src/scenes" "$course/"
    for step in 18 21; do
      run_lab lin "$tmp/tour$step.lin" --tour "$course/tours/lecture10.ini" --step $step
      keys s; quit
      run_lab win "$tmp/tour$step.win" --tour "$(winpath "$course/tours/lecture10.ini")" --step $step
      grep -q '^saved ' "$out" && fail "saved before s"
      keys s; quit
      same_save "tour step $step by $(winpath "$course")\\tours\\lecture10.ini" \
        "$tmp/tour$step.lin" "$tmp/tour$step.win"
    done
    run_lab lin "$tmp/ex.lin" --exercise "$course/exercises/lecture10.ini" --step 3
    keys s; quit
    run_lab win "$tmp/ex.win" --exercise "$(winpath "$course/exercises/lecture10.ini")" --step 3
    keys s; quit
    same_save "exercise 3 by a Windows path" "$tmp/ex.lin" "$tmp/ex.win"
    # A scene file by a relative path with backslashes, from the course folder.
    mkdir -p "$course/run.lin" "$course/run.win"
    (cd "$course" && run_lab lin "$course/run.lin" --scene "../scenes/spotlight.ini" --mode interpolate
     keys s; quit
     run_lab win "$course/run.win" --scene '..\scenes\spotlight.ini' --mode interpolate
     keys s; quit
     same_save "a scene by ..\\scenes\\spotlight.ini" "$course/run.lin" "$course/run.win") || exit 1
    ;;
  save)
    # s writes PNG and INI; a lab-0001.png already there is kept; an INI
    # already there under the next name is replaced (MoveFileExA, which
    # msvcrt's rename is not); a second s writes the next pair; no
    # temporary file is left.
    d=$tmp/save.win
    mkdir -p "$d"
    echo keep >"$d/lab-0001.png"
    echo old >"$d/lab-0002.ini"
    run_lab win "$d" --rotate 20,30 --mode interpolate
    keys s
    path=$(sed -n 's/^saved //p' "$out" | tr -d '\r' | tail -n 1)
    [ "$path" = "$(winpath "$(cd "$d" && pwd -P)")\\lab-0002.png" ] ||
      fail "expected 'saved $(winpath "$d")\\lab-0002.png', got '$path'"
    [ "$(cat "$d/lab-0001.png")" = keep ] || fail "lab-0001.png was overwritten"
    grep -q '^\[view\]' "$d/lab-0002.ini" || fail "lab-0002.ini was not replaced: $(head -c 80 "$d/lab-0002.ini")"
    keys Left s
    [ -s "$d/lab-0003.png" ] && [ -s "$d/lab-0003.ini" ] || fail "a second s did not write lab-0003.png and .ini"
    quit
    ls "$d" | grep -q tmp && fail "a temporary file was left behind: $(ls "$d" | tr '\n' ' ')"
    run_lab lin "$tmp/save.lin" --rotate 20,30 --mode interpolate
    keys s Left s; quit
    # The exe's names are one on, past the kept lab-0001.png.
    "$pngeq" "$tmp/save.lin/lab-0001.png" "$d/lab-0002.png" >/dev/null || fail "lab-0002.png differs from Linux's"
    "$pngeq" "$tmp/save.lin/lab-0002.png" "$d/lab-0003.png" >/dev/null || fail "lab-0003.png differs from Linux's"
    cmp -s "$tmp/save.lin/lab-0002.ini" "$d/lab-0003.ini" || fail "lab-0003.ini differs from Linux's"
    echo "save: PNG and INI written, an INI replaced, the kept file kept, no temporary file"
    ;;
  exit)
    # A bad argument: exit 2 and the same one-line message as on Linux.
    for bad in "--mode bogus" "--depth 11" "--size 0x0" "--frobnicate"; do
      # shellcheck disable=SC2086
      "$lab" $bad >/dev/null 2>"$tmp/lin.err"; ls=$?
      # shellcheck disable=SC2086
      wine "$exe" $bad >/dev/null 2>"$tmp/win.err"; ws=$?
      tr -d '\r' <"$tmp/win.err" >"$tmp/win1.err"
      [ "$ws" -eq 2 ] || fail "'$bad': the exe exited $ws, expected 2"
      [ "$ls" -eq 2 ] || fail "'$bad': the Linux lab exited $ls, expected 2"
      [ "$(wc -l <"$tmp/win1.err")" -eq 1 ] || fail "'$bad': expected one line on stderr, got: $(cat "$tmp/win1.err")"
      cmp -s "$tmp/lin.err" "$tmp/win1.err" ||
        fail "'$bad': the messages differ: '$(cat "$tmp/lin.err")' against '$(cat "$tmp/win1.err")'"
      echo "'$bad': exit 2, $(cat "$tmp/win1.err")"
    done
    # q exits 0.
    run_lab win "$tmp/q.win"
    quit
    echo "q: exit 0"
    ;;
  write-fail)
    # The writer's OS steps failing under Windows (SHADING_OS_FAIL, os/file.h):
    # s says why on one line, and leaves neither the PNG nor a temporary file.
    for step in open write fsync rename; do
      d=$tmp/fail-$step
      export SHADING_OS_FAIL=$step
      run_lab win "$d" --rotate 20,30
      unset SHADING_OS_FAIL
      keys s
      quit
      tr -d '\r' <"$d/err" | grep -v '^freeglut\|^This is quite likely' >"$d/err1"
      [ "$(wc -l <"$d/err1")" -eq 1 ] || fail "$step: expected one line on stderr, got: $(cat "$d/err1")"
      grep -q "^shading-lab: cannot save a screenshot: cannot write 'lab-0001.png': " "$d/err1" ||
        fail "$step: unexpected message: $(cat "$d/err1")"
      left=$(ls "$d" | grep -v '^out$\|^err$\|^err1$' | tr '\n' ' ')
      [ -z "$left" ] || fail "$step: left behind: $left"
      echo "$step: $(cat "$d/err1")"
    done
    ;;
  no-display)
    # No DISPLAY in the program's Windows environment (cmd's set removes
    # it; Wine's own X driver has it already): the lab must start, draw
    # and quit, as on a Windows machine, where nobody sets DISPLAY.
    d=$tmp/nd
    mkdir -p "$d"
    cp "$exe" "$d/shading-lab.exe"
    (cd "$d" && wine cmd /c 'set DISPLAY=&& set') >"$tmp/env.txt" 2>/dev/null
    grep -qi '^DISPLAY=' "$tmp/env.txt" && fail "cmd's environment still has DISPLAY"
    grep -qi '^PATH=' "$tmp/env.txt" || fail "cmd printed no environment: $(head -c 200 "$tmp/env.txt")"
    run_lab win-nodisplay "$d" --rotate 20,30
    keys s
    quit
    run_lab lin "$tmp/nd.lin" --rotate 20,30
    keys s; quit
    same_save "without DISPLAY" "$tmp/nd.lin" "$d"
    ;;
  *)
    fail "unknown case '$case_name'"
    ;;
esac
echo "PASS wine.$case_name"
