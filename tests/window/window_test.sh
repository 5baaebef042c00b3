#!/usr/bin/env bash
# One real-window test of shading-lab (see tests/window/README in docs/window.md).
#   window_test.sh CASE LAB RENDER WINCMP OUTDIR
#
# Each run starts its own Xvfb on a free display, opens shading-lab there
# with --no-hud --trace at a known size, types keys with xdotool (XTEST, as
# a person's keyboard), waits until the lab's trace says it drew a frame
# after the last key, captures the window with xwd and compares it with
# shading-render's image of the same key sequence (--keys): at most 2
# levels per channel, no pixel excepted.  Whatever happens, the trap kills
# the lab and the X server and removes the scratch directory.
set -u
case_name=$1 lab=$2 render=$3 wincmp=$4 outdir=$5
SIZE=${SIZE:-240x200}
W=${SIZE%x*} H=${SIZE#*x}
. "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"
sl_harness "window.$case_name" shading-window Xvfb xdotool xwd

# A free display (tests/window/xvfb.sh); the screen is large enough for
# the resize test's 1x2000 and 2000x1.
start_x() {
  sl_start_xvfb 90 160 2100x2100x24 "$tmp" ||
    fail "no free X display from :90 to :160 (Xvfb said: $(tail -n 1 "$tmp/xvfb.log"))"
}

# Frames the lab has drawn so far, and keys it has handled.
frames() { grep -c '^frame ' "$tmp/lab.out" 2>/dev/null || true; }
keys_handled() { grep -c '^key ' "$tmp/lab.out" 2>/dev/null || true; }

# Waits until the lab has handled $1 keys in all and drawn a frame after
# the last of them (the trace line comes after glutSwapBuffers + glFinish).
wait_drawn() {
  local want=$1 i
  for i in $(seq $((START_WAIT * 20))); do
    if [ "$(keys_handled)" -ge "$want" ] &&
       grep '^frame ' "$tmp/lab.out" | tail -n 1 | grep -q "keys=$want "; then
      return 0
    fi
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited while waiting for key $want"
    sleep 0.05
  done
  fail "no frame drawn after $want keys within $START_WAIT s"
}

# Starts the lab with state flags "$@" (kept in LAB_ARGS: shading-render
# gets the same ones), waits for its first frame and finds its window.
NOHUD=--no-hud
START_WAIT=60 # seconds to the first frame (and to each frame after a key): a loaded CI machine
WRAP=()       # a command to run the lab under (valgrind)
start_lab() {
  LAB_ARGS=("$@")
  (cd "$tmp/cwd" && exec ${WRAP[@]+"${WRAP[@]}"} "$lab" $NOHUD --trace --size "$SIZE" "$@") \
    >"$tmp/lab.out" 2>"$tmp/lab.err" &
  lpid=$!
  local i
  for i in $(seq $((START_WAIT * 20))); do
    [ "$(frames)" -ge 1 ] && break
    kill -0 "$lpid" 2>/dev/null || fail "shading-lab exited at start"
    sleep 0.05
  done
  [ "$(frames)" -ge 1 ] || fail "shading-lab drew no frame within $START_WAIT s"
  wid=$(xdotool search --pid "$lpid" --name '^shading-lab' | head -n 1)
  [ -n "$wid" ] || fail "no shading-lab window found"
  # freeglut asks for (-1,-1) when no position is given; with no window
  # manager that is where the window stays, one pixel off screen, so xwd
  # would clip it.
  xdotool windowmove --sync "$wid" 0 0 >/dev/null 2>&1 || xdotool windowmove "$wid" 0 0
  xdotool windowfocus --sync "$wid" 2>/dev/null || xdotool windowfocus "$wid"
  sent=0
}

# Types xdotool key names; counts them so wait_drawn knows what to expect.
type_keys() {
  [ $# -eq 0 ] && return 0
  xdotool key --clearmodifiers --delay 20 "$@" || fail "xdotool could not type $*"
  sent=$((sent + $#))
  wait_drawn "$sent"
}

# The --keys spelling of xdotool key names.
to_seq() {
  local k s=""
  for k in "$@"; do
    case $k in
      plus) s+="+" ;; minus) s+="-" ;; equal) s+="=" ;;
      Left) s+="<left>" ;; Right) s+="<right>" ;; Up) s+="<up>" ;; Down) s+="<down>" ;;
      Escape) s+="<esc>" ;;
      shift+Left) s+="<s-left>" ;; shift+Right) s+="<s-right>" ;;
      shift+Up) s+="<s-up>" ;; shift+Down) s+="<s-down>" ;;
      ctrl+Left) s+="<c-left>" ;; ctrl+Right) s+="<c-right>" ;;
      ctrl+Up) s+="<c-up>" ;; ctrl+Down) s+="<c-down>" ;;
      greater) s+="<gt>" ;;
      *) s+=$k ;;
    esac
  done
  printf '%s' "$s"
}

capture() { # NAME: the window as $tmp/NAME.png
  xwd -silent -id "$wid" -out "$tmp/$1.xwd" || fail "xwd could not capture the window"
  "$wincmp" png "$tmp/$1.xwd" "$tmp/$1.png" || fail "could not convert the capture"
}

# Renders the same state headless (the lab's flags, then the keys) and
# compares; the capture is retried a few times in case the X server shows
# the frame a moment after the trace line.
expect_render() { # NAME KEY-NAMES...
  local name=$1 i
  shift
  "$render" --size "$SIZE" ${LAB_ARGS[@]+"${LAB_ARGS[@]}"} --keys "$(to_seq "$@")" \
    -o "$tmp/$name.render.png" || fail "shading-render --keys '$(to_seq "$@")' failed"
  for i in 1 2 3 4 5; do
    capture "$name"
    "$wincmp" same "$tmp/$name.png" "$tmp/$name.render.png" "$outdir" "$case_name-$name" \
      >"$tmp/cmp.txt" && { echo "$name: $(head -n 1 "$tmp/cmp.txt")"; return 0; }
    sleep 0.2
  done
  cat "$tmp/cmp.txt"
  fail "window after keys '$*' differs from shading-render ${LAB_ARGS[*]:-} --keys '$(to_seq "$@")'"
}

wait_exit() { # expected status
  local i st
  for i in $(seq $((START_WAIT * 20))); do
    kill -0 "$lpid" 2>/dev/null || break
    sleep 0.05
  done
  kill -0 "$lpid" 2>/dev/null && fail "shading-lab still running $START_WAIT s after the quit key"
  wait "$lpid"
  st=$?
  lpid=""
  [ "$st" -eq "$1" ] || fail "shading-lab exited with $st, expected $1"
}

mkdir -p "$tmp/cwd" "$outdir"
start_x

# The mouse, with xdotool's pointer (XTEST, as a person's mouse): the
# window is at (0,0), so window and screen coordinates agree.  Each helper
# waits for the keys the lab's trace says the mouse sent (mouse.h: a key
# per step of a drag, one per wheel click).
mouse_drag() { # BUTTON X0 Y0 X1 Y1 KEYS-EXPECTED [MODIFIER]
  local b=$1 x0=$2 y0=$3 x1=$4 y1=$5 n=$6 mod=${7:-} i
  [ -n "$mod" ] && xdotool keydown "$mod"
  xdotool mousemove --sync "$x0" "$y0" mousedown "$b" || fail "xdotool could not press button $b"
  # Several motion events on the way, as a hand makes them.
  for i in 1 2 3 4 5; do
    xdotool mousemove --sync $((x0 + (x1 - x0) * i / 5)) $((y0 + (y1 - y0) * i / 5))
  done
  xdotool mouseup "$b"
  [ -n "$mod" ] && xdotool keyup "$mod"
  sent=$((sent + n))
  wait_drawn "$sent"
}
wheel() { # CLICKS... (4 away from the user, 5 toward)
  local c
  # Over the window: the X server sends a click where the pointer is.
  xdotool mousemove --sync 100 100
  for c in "$@"; do xdotool click "$c" || fail "xdotool could not click $c"; done
  sent=$((sent + $#))
  wait_drawn "$sent"
}
# The HUD's lines of the last frame drawn (--trace prints them after it).
last_hud() { awk '/^frame /{h=""; next} /^hud /{h=h substr($0, 5) "\n"} END{printf "%s", h}' "$tmp/lab.out"; }
last_frame() { grep '^frame ' "$tmp/lab.out" | tail -n 1; }
hud_has() { last_hud | grep -qF -- "$1" || { last_hud; fail "the HUD does not say '$1'"; }; }
hud_lacks() { ! last_hud | grep -qF -- "$1" || { last_hud; fail "the HUD still says '$1'"; }; }
# Repeats a word: rep 3 Right -> Right Right Right.
rep() { local i; for ((i = 0; i < $1; i++)); do printf '%s ' "$2"; done; }

# The keys typed so far, for the headless render of the same sequence.
all=()
step() { all+=("$@"); type_keys "$@"; expect_render "$1-step${#all[@]}" "${all[@]}"; }

case $case_name in
  keys-default) start_lab; expect_render start ;;
  keys-modes) start_lab; step 2; step 3; step m; step 1; step m m ;;
  keys-depth)
    start_lab; step 3 plus; step plus plus; step minus; step equal
    # Depths 3, 4 and 5 were each shown twice or more: the cache built each
    # mesh once (the smooth mesh at depths 3-5, plus whatever the first
    # flat frame needed), and going back and forth builds nothing new.
    b1=$(grep '^frame ' "$tmp/lab.out" | tail -n 1 | sed 's/.*mesh_builds=\([0-9]*\).*/\1/')
    all+=(minus minus plus plus); type_keys minus minus plus plus
    b2=$(grep '^frame ' "$tmp/lab.out" | tail -n 1 | sed 's/.*mesh_builds=\([0-9]*\).*/\1/')
    [ -n "$b1" ] && [ "$b1" = "$b2" ] || fail "revisiting depths 3-5 built meshes again: mesh_builds $b1 -> $b2"
    all+=(plus); type_keys plus
    b3=$(grep '^frame ' "$tmp/lab.out" | tail -n 1 | sed 's/.*mesh_builds=\([0-9]*\).*/\1/')
    [ "$b3" -eq $((b2 + 1)) ] || fail "depth 6 for the first time: expected one new build, mesh_builds $b2 -> $b3"
    expect_render d6 "${all[@]}"
    ;;
  keys-arrows) start_lab; step 3 Right Right; step Down; step Left Up Up; step 1 Right ;;
  keys-polygon) start_lab; step p; step 3 plus; step p ;;
  keys-adaptive)
    # M twice: the adaptive mesh, picked for the window's own size, the
    # same as shading-render's at that size; it follows a turn and line mode.
    start_lab --scene highlight --rotate 20,30; step 3 plus plus M M; step Right; step p ;;
  keys-lights)
    # The light and material keys, Shift+arrows through glutGetModifiers.
    start_lab --rotate 20,30; step 3 l; step shift+Right shift+Up; step t a; step L d x n; step shift+Left r ;;
  keys-reset) start_lab; step 3 plus Right Down p; step r ;;
  keys-panel-back)
    # The panel's numbers backwards: X11 sends Shift+Tab as ISO_Left_Tab,
    # which freeglut passes to no callback, so Ctrl+Tab does it too.  Two
    # Tabs select the scene ambient's green, Ctrl+Tab goes back to red.
    start_lab
    type_keys g Tab Tab
    grep '^key ' "$tmp/lab.out" | tail -n 1 | grep -q 'GL_LIGHT_MODEL_AMBIENT, green' ||
      fail "two Tabs did not select the ambient's green: $(grep '^key ' "$tmp/lab.out" | tail -n 1)"
    type_keys ctrl+Tab
    last=$(grep '^key ' "$tmp/lab.out" | tail -n 1)
    case $last in
      *'name=<s-tab>'*'GL_LIGHT_MODEL_AMBIENT, red'*) echo "ctrl+Tab: $last" ;;
      *) fail "ctrl+Tab did not select the previous number: $last" ;;
    esac
    ;;
  flat-roundtrip)
    # flat -> subdivide -> flat: no GL state may leak from one mode to the next.
    start_lab --rotate 20,30
    capture first
    type_keys 3 plus
    capture middle
    type_keys 1
    capture again
    "$wincmp" differ "$tmp/first.png" "$tmp/middle.png" >/dev/null ||
      fail "subdivide looks like flat: the round trip would prove nothing"
    "$wincmp" same "$tmp/again.png" "$tmp/first.png" "$outdir" "$case_name" ||
      fail "flat after subdivide differs from the first flat image"
    ;;
  depth-cap)
    # + held down for 3 s (the X server's autorepeat, as a person holds a
    # key): the depth stops at the cap, the handler says so, the lab keeps
    # drawing and answers q at once (it did not freeze building meshes).
    start_lab --mode subdivide --depth 5
    xdotool keydown plus || fail "xdotool keydown failed"
    sleep 3
    xdotool keyup plus
    # The last repeats may still be queued: wait until the count stands.
    n=-1
    while [ "$(keys_handled)" != "$n" ]; do n=$(keys_handled); sleep 1; done
    [ "$n" -ge 4 ] || fail "holding + gave only $n key events (no autorepeat?)"
    sent=$n
    wait_drawn "$n"
    grep -q 'message=depth is at its cap' "$tmp/lab.out" || fail "no depth-cap message after holding +"
    grep '^frame ' "$tmp/lab.out" | tail -n 1 | grep -q 'depth=8 ' ||
      fail "depth is not at the cap 8: $(grep '^frame ' "$tmp/lab.out" | tail -n 1)"
    echo "holding + for 3 s: $n key events, $(frames) frames"
    for _ in $(seq "$n"); do all+=(plus); done
    expect_render capped "${all[@]}"
    xdotool key q
    wait_exit 0
    ;;
  compare)
    # One key shows every mode; the window equals the headless sheet, made
    # both by the same keys and by --compare.
    SIZE=480x200
    start_lab --rotate 20,30
    step 3 plus c
    "$render" --size "$SIZE" --rotate 20,30 --depth 3 --compare -o "$tmp/flag.png" ||
      fail "shading-render --compare failed"
    capture sheet
    "$wincmp" same "$tmp/sheet.png" "$tmp/flag.png" "$outdir" "$case_name-flag" ||
      fail "the window's compare view differs from shading-render --compare"
    step c
    ;;
  save)
    start_lab --rotate 20,30
    # A file of that name already there must be kept, not overwritten.
    echo keep >"$tmp/cwd/lab-0001.png"
    type_keys 3 plus p s
    path=$(sed -n 's/^saved //p' "$tmp/lab.out" | tail -n 1)
    # The absolute path, so that a student finds the file.
    cwd=$(cd "$tmp/cwd" && pwd -P)
    [ "$path" = "$cwd/lab-0002.png" ] || fail "expected 'saved $cwd/lab-0002.png' on stdout, got '$path'"
    [ "$(cat "$tmp/cwd/lab-0001.png")" = keep ] || fail "lab-0001.png was overwritten"
    "$render" --size "$SIZE" --rotate 20,30 --keys "3+p" -o "$tmp/expected.png" || fail "shading-render failed"
    "$wincmp" same "$path" "$tmp/expected.png" "$outdir" "$case_name" ||
      fail "the screenshot differs from shading-render's image of the same state"
    type_keys s
    [ -s "$tmp/cwd/lab-0003.png" ] || fail "a second s did not write lab-0003.png"
    ls "$tmp/cwd"/.*tmp* >/dev/null 2>&1 && fail "a temporary file was left behind"
    ;;
  keys-shift-arrows)
    # All four Shift+arrows, each alone, on a point light that is not at
    # the centre (a direction key that sent its opposite would be caught).
    start_lab --scene point --mode subdivide --depth 3 --rotate 20,30
    step shift+Up; step shift+Down shift+Down; step shift+Left; step shift+Right shift+Right
    ;;
  keys-normalize)
    # o through all seven cases of slides 43-45 and back to the first: a
    # case that leaves GL_NORMALIZE or GL_RESCALE_NORMAL on would make the
    # next "wrong" case look right in the window, not in shading-render.
    start_lab --mode subdivide --depth 3 --rotate 20,30
    for _ in 1 2 3 4 5 6 7; do step o; done
    ;;
  light-motion)
    # O: light 0 circles on the window's timer, with no key pressed; a
    # second O stops it where it is.
    start_lab --scene point --mode subdivide --depth 3
    capture before
    type_keys O
    sleep 1
    capture moving1
    sleep 1
    capture moving2
    "$wincmp" differ "$tmp/moving1.png" "$tmp/before.png" >/dev/null || fail "O does not move the light"
    "$wincmp" differ "$tmp/moving2.png" "$tmp/moving1.png" >/dev/null || fail "the light stops by itself"
    type_keys O
    sleep 0.3
    capture stopped1
    sleep 1
    capture stopped2
    "$wincmp" same "$tmp/stopped2.png" "$tmp/stopped1.png" "$outdir" "$case_name" >/dev/null ||
      fail "a second O does not stop the light"
    ;;
  keys-fine)
    # Ctrl+arrows turn 1 degree (the mouse's Shift+drag sends them).
    start_lab --mode subdivide --depth 3; step ctrl+Right ctrl+Right; step ctrl+Up; step ctrl+Left ctrl+Down ctrl+Down
    ;;
  mouse-drag)
    # 100 pixels right and 50 down with the left button: 10 Right and 5
    # Down (5 degrees per 10 pixels), the same picture as those keys.
    start_lab --mode subdivide --depth 3
    mouse_drag 1 100 100 200 150 15
    all+=($(rep 10 Right) $(rep 5 Down)); expect_render drag "${all[@]}"
    # Back up and left again, part of it: 30 left and 20 up.
    mouse_drag 1 150 120 120 100 5
    all+=($(rep 3 Left) $(rep 2 Up)); expect_render back "${all[@]}"
    ;;
  error-drag)
    # A burst of drag events in the error view at projector size, then a
    # key at once: the lab draws the newest rotation and drops the stale
    # ones (GLUT handles every pending event before it draws again), and
    # the key is answered within one frame after the burst.  50 motion
    # events of 4 pixels: 20 Right (mouse.h: 5 degrees per 10 pixels).
    SIZE=1280x960 W=1280 H=960
    start_lab --mode error --depth 3
    before=$(frames)
    # One xdotool for the whole burst: the events come faster than frames.
    moves=()
    for i in $(seq 50); do moves+=(mousemove --sync $((300 + 4 * i)) 400); done
    xdotool mousemove --sync 300 400 mousedown 1 "${moves[@]}" mouseup 1 key --clearmodifiers Up ||
      fail "xdotool could not drag and type Up"
    sent=21
    wait_drawn "$sent"
    drawn=$(($(frames) - before))
    # Frames drawn with every drag key handled but not yet the key.
    between=$(grep '^frame ' "$tmp/lab.out" | grep -c ' keys=20 ')
    echo "20 drag keys and a key: $drawn frames drawn, $between between the burst and the key"
    [ "$drawn" -le 10 ] || fail "$drawn frames for 20 drag steps and a key: stale rotations were drawn"
    [ "$between" -le 1 ] || fail "$between frames drawn after the burst before the key was answered"
    last_frame | grep -q ' rotate=[^ ]*,[^ ]* ' || fail "no rotation in the trace: $(last_frame)"
    all+=($(rep 20 Right) Up); expect_render burst "${all[@]}"
    ;;
  mouse-fine)
    # Shift+drag: 30 right and 20 up are 3 and 2 one-degree turns.
    start_lab --mode subdivide --depth 3
    mouse_drag 1 100 100 130 80 5 shift
    all+=($(rep 3 ctrl+Right) $(rep 2 ctrl+Up)); expect_render fine "${all[@]}"
    ;;
  mouse-wheel)
    # Three clicks away from the user, one toward: + + + -.
    start_lab --mode subdivide --depth 1
    wheel 4 4 4 5
    last_frame | grep -q ' depth=3 ' || fail "the wheel did not leave depth 3: $(last_frame)"
    all+=(plus plus plus minus); expect_render wheel "${all[@]}"
    ;;
  mouse-light)
    # Right-drag moves light 0: a point light in the view plane, 50 right
    # and 30 up are 5 Shift+Right and 3 Shift+Up; a directional light turns.
    start_lab --scene point --mode subdivide --depth 3 --rotate 20,30
    mouse_drag 3 120 100 170 70 8
    all+=($(rep 5 shift+Right) $(rep 3 shift+Up)); expect_render point "${all[@]}"
    ;;
  mouse-orbit)
    # The middle drag orbits the camera: 60 right and 40 down are 6 [ (the
    # camera swings towards -x, the picture follows the hand) and 4 }
    # (it rises), the picture of those keys.
    start_lab --scene highlight --mode subdivide --depth 3
    mouse_drag 2 100 100 160 140 10
    for i in 1 2 3 4 5 6; do all+=("["); done
    for i in 1 2 3 4; do all+=("}"); done
    expect_render orbit "${all[@]}"
    ;;
  mouse-light-directional)
    start_lab --scene directional --mode subdivide --depth 3
    mouse_drag 3 120 100 80 140 8
    all+=($(rep 4 shift+Left) $(rep 4 shift+Down)); expect_render directional "${all[@]}"
    ;;
  hud-words)
    # What the HUD says, read from --trace's copy of its lines.
    NOHUD="" SIZE=600x600
    start_lab --depth 5
    # Flat keeps the state's depth for subdivide: both are named.
    hud_has "mode flat  icosahedron, not subdivided (depth 5 is subdivide's)"
    # The error view names what it measures, and so does the title.
    type_keys 1 5
    hud_has "mode error of flat  icosahedron, not subdivided (depth 5 is subdivide's)"
    title=$(xdotool getwindowname "$wid")
    [ "$title" = "shading-lab: error of flat, depth 5 (drawn: 0)" ] || fail "title '$title'"
    type_keys 3 5
    hud_has "mode error of subdivide d5"
    # The figure is the frame's own: the one the trace measured for it.
    ms=$(last_frame | sed 's/.*picture_ms=\([0-9.]*\).*/\1/')
    hud_has "this frame $ms ms"
    # The build of a deep mesh belongs to the key that asked for it.
    type_keys 3 plus plus plus
    if grep -q '^hud depth 8 mesh built once' "$tmp/lab.out"; then
      type_keys r
      hud_lacks "mesh built once"
    else
      echo "note: no depth 8 build took 100 ms here, the build message was not shown"
    fi
    # A message is the key's: the next key takes it away (cheap frames:
    # r is back at the opened depth 5, six - reach "already 0").
    type_keys r minus minus minus minus minus minus
    hud_has "depth is already 0"
    type_keys p
    hud_lacks "depth is already 0"
    # And a message goes by itself after a few seconds: a frame comes
    # without it, with no key pressed.
    type_keys minus
    hud_has "depth is already 0"
    keys_now=$(keys_handled)
    for _ in $(seq 600); do
      last_frame | grep -q " keys=$keys_now " && ! last_hud | grep -qF "depth is already 0" && break
      sleep 0.05
    done
    hud_lacks "depth is already 0"
    [ "$(keys_handled)" = "$keys_now" ] || fail "a key came while waiting for the message to go"
    # A screenshot's absolute path, in the HUD as on stdout.
    type_keys s
    cwd=$(cd "$tmp/cwd" && pwd -P)
    grep -q "^saved $cwd/lab-0001.png\$" "$tmp/lab.out" || fail "stdout lacks 'saved $cwd/lab-0001.png'"
    hud_has "saved $cwd/lab-0001.png"
    ;;
  depth-auto)
    # --depth auto picks again for a new size and after a key that changes
    # the scene, as shading-render --depth auto --size --keys does.
    start_lab --depth auto --mode subdivide
    want=$("$render" --depth auto --size "$SIZE" --stats | sed -n 's/^depth=//p')
    last_frame | grep -q " depth=$want " || fail "start: expected depth $want: $(last_frame)"
    all+=($(rep 6 t)); type_keys "${all[@]}"
    want=$("$render" --depth auto --size "$SIZE" --keys tttttt --stats | sed -n 's/^depth=//p')
    last_frame | grep -q " depth=$want " || fail "after t x6: expected depth $want: $(last_frame)"
    expect_render pearl "${all[@]}"
    xdotool windowsize "$wid" 400 400
    SIZE=400x400
    all+=(p p); type_keys p p
    last_frame | grep -q "size=400x400" || fail "the lab did not draw at 400x400: $(last_frame)"
    want=$("$render" --depth auto --size 400x400 --keys ttttttpp --stats | sed -n 's/^depth=//p')
    last_frame | grep -q " depth=$want " || fail "at 400x400: expected depth $want: $(last_frame)"
    expect_render resized "${all[@]}"
    ;;
  quit-q) start_lab; type_keys 3; xdotool key q; wait_exit 0 ;;
  quit-esc) start_lab; type_keys 3; xdotool key Escape; wait_exit 0 ;;
  resize)
    # Degenerate sizes: X refuses a 0-pixel window (BadValue), so a 0
    # height is asked for and whatever X grants is taken; then 1x2000,
    # 2000x1, 1x1 and back.  At each size the lab draws the single view
    # and the compare view (c twice), then must still equal the headless image.
    start_lab --mode subdivide --depth 3 --rotate 20,30
    for s in "$W 0" "1 2000" "2000 1" "1 1" "$W $H"; do
      # No --sync: xdotool would wait 15 s for a 0 height that never comes.
      # The server handles the resize before the keys typed next, so the
      # frames drawn for them are at the new size.
      # shellcheck disable=SC2086
      xdotool windowsize "$wid" $s >/dev/null 2>&1 || true
      kill -0 "$lpid" 2>/dev/null || fail "shading-lab died after a resize to $s"
      all+=(c c)
      type_keys c c
    done
    echo "sizes drawn: $(grep -o 'size=[0-9]*x[0-9]*' "$tmp/lab.out" | uniq | sed 's/size=//' | tr '\n' ' ')"
    grep -q "size=1x2000" "$tmp/lab.out" || fail "the lab never drew at 1x2000"
    grep -q "size=2000x1" "$tmp/lab.out" || fail "the lab never drew at 2000x1"
    expect_render back "${all[@]}"
    ;;
  hud-help)
    # With the overlay on: the HUD is drawn over the picture, h swaps it
    # for the help, and s still saves the picture without either.
    NOHUD=""
    start_lab --rotate 20,30
    "$render" --size "$SIZE" --rotate 20,30 -o "$tmp/plain.png" || fail "shading-render failed"
    capture hud
    "$wincmp" differ "$tmp/hud.png" "$tmp/plain.png" >/dev/null || fail "no HUD is drawn"
    type_keys h
    capture help
    "$wincmp" differ "$tmp/help.png" "$tmp/hud.png" >/dev/null || fail "h does not show the help"
    "$wincmp" differ "$tmp/help.png" "$tmp/plain.png" >/dev/null || fail "the help is not drawn"
    type_keys s
    "$wincmp" same "$tmp/cwd/lab-0001.png" "$tmp/plain.png" "$outdir" "$case_name" ||
      fail "the screenshot holds the overlay"
    type_keys h
    capture nohelp
    "$wincmp" differ "$tmp/nohelp.png" "$tmp/help.png" >/dev/null || fail "a second h leaves the help on"
    ;;
  tour-opens)
    # --tour FILE opens on step 1 with its caption in a band of its own
    # (the trace's caption lines, joined), says that PgDn goes on, and
    # PgDn shows step 2's caption; the HUD repeats neither.
    NOHUD="" SIZE=600x600
    tour="$(dirname "$0")/../../tours/lecture10.ini"
    n=$(grep -c '^\[step\]' "$tour")
    start_lab --tour "$tour"
    last_caption() { awk '/^frame /{c=""; next} /^caption /{c=c (c ? " " : "") substr($0, 9)} END{print c}' "$tmp/lab.out"; }
    last_caption | grep -q "^1/$n slides" || fail "no step 1 caption: '$(last_caption)'"
    hud_has "PgDn the next step"
    type_keys Next
    last_caption | grep -q "^2/$n slides 4, 22: A light is four vectors" || fail "PgDn: '$(last_caption)'"
    last_caption | grep -q "Arrows turn only the sphere.$" || fail "step 2's caption is cut: '$(last_caption)'"
    hud_lacks "2/$n"
    ;;
  help-pages)
    # At 600x600 the help is in pages beside the picture: h shows the next
    # page (the trace names it), PgUp the one before, and h on the last
    # page closes the help, leaving the window as it was before it (no
    # HUD, whose frame time changes from frame to frame).
    SIZE=600x600
    start_lab --rotate 20,30
    capture hud
    type_keys h
    capture page1
    "$wincmp" differ "$tmp/page1.png" "$tmp/hud.png" >/dev/null || fail "h does not show the help"
    type_keys h
    grep -q "help_page=2" "$tmp/lab.out" || fail "a second h does not show page 2"
    capture page2
    "$wincmp" differ "$tmp/page2.png" "$tmp/page1.png" >/dev/null || fail "page 2 is page 1"
    type_keys Prior
    capture back1
    "$wincmp" same "$tmp/back1.png" "$tmp/page1.png" "$outdir" "$case_name" ||
      fail "PgUp does not return to page 1"
    # h until the help closes: at most as many pages as the key table has rows.
    for _ in $(seq 80); do
      type_keys h
      capture after
      "$wincmp" same "$tmp/after.png" "$tmp/hud.png" "$outdir" "$case_name" >/dev/null 2>&1 && break
    done
    "$wincmp" same "$tmp/after.png" "$tmp/hud.png" "$outdir" "$case_name" ||
      fail "h after the last page does not close the help"
    ;;
  plate-pages)
    # At 400x300 the plate's 32 names are whole only on pages: P opens page
    # 1 and its message names the pages, P shows page 2 (another picture),
    # and P after the last page closes the plate.
    SIZE=400x300
    start_lab
    capture before
    type_keys P
    grep -q "message=plate page 1/[2-9]" "$tmp/lab.out" ||
      fail "P does not name the plate's pages: '$(grep '^key' "$tmp/lab.out" | tail -n 1)'"
    pages=$(grep -o "message=plate page 1/[0-9]*" "$tmp/lab.out" | tail -n 1 | sed 's|.*/||')
    capture page1
    "$wincmp" differ "$tmp/page1.png" "$tmp/before.png" >/dev/null || fail "P does not show the plate"
    type_keys P
    grep -q "message=plate page 2/$pages" "$tmp/lab.out" || fail "a second P does not show page 2"
    capture page2
    "$wincmp" differ "$tmp/page2.png" "$tmp/page1.png" >/dev/null || fail "page 2 is page 1"
    for ((i = 2; i <= pages; i++)); do type_keys P; done
    capture after
    "$wincmp" same "$tmp/after.png" "$tmp/before.png" "$outdir" "$case_name" ||
      fail "P after page $pages of $pages does not close the plate"
    ;;
  valgrind)
    # Start, draw both views, save, quit: nothing definitely lost and no
    # memory error in our code (tests/valgrind.supp: the driver's own, each
    # entry explained).  Slow: llvmpipe runs on valgrind's CPU.
    command -v valgrind >/dev/null || fail "valgrind is not installed"
    START_WAIT=150
    # --keep-debuginfo: the driver is unloaded at exit; without it its frames
    # have no object name and the suppressions could not name the driver.
    WRAP=(valgrind --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite --keep-debuginfo=yes
          --suppressions="$(dirname "$0")/../valgrind.supp" --num-callers=40)
    SIZE=160x120
    start_lab --mode subdivide --depth 3
    type_keys c s
    xdotool key q
    wait_exit 0
    ;;
  *) fail "unknown case '$case_name'" ;;
esac
echo "PASS window.$case_name"
