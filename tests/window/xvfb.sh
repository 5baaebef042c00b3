# xvfb.sh - sourced by the window tests and tools: one way to get an X server,
# and the harness the tests share.
#
#   sl_start_xvfb FIRST LAST SCREEN DIR
#
# Starts Xvfb on the first free display number in FIRST..LAST with screen
# SCREEN (WxHxDEPTH), waits until it takes clients (-displayfd), and sets
# xpid and DISPLAY; its log is DIR/xvfb.log.  Returns 1 when no display
# could be had.  Xvfb itself refuses a number whose lock file exists, so
# several tests starting at once are safe; callers that run beside each
# other use ranges of their own.  The caller kills $xpid when done.
sl_start_xvfb() {
  local first=$1 last=$2 screen=$3 dir=$4 n
  for n in $(seq "$first" "$last"); do
    [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] && continue
    : >"$dir/displayfd"
    Xvfb ":$n" -screen 0 "$screen" -nolisten tcp -noreset -displayfd 3 \
      3>"$dir/displayfd" >"$dir/xvfb.log" 2>&1 &
    xpid=$!
    for _ in $(seq 200); do
      if [ -s "$dir/displayfd" ]; then
        export DISPLAY=":$n"
        return 0
      fi
      kill -0 "$xpid" 2>/dev/null || break
      sleep 0.05
    done
    kill "$xpid" 2>/dev/null
    wait "$xpid" 2>/dev/null
    xpid=""
  done
  return 1
}

# sl_harness NAME TMPNAME TOOL... : what every window test starts with.
# Makes $tmp, a scratch directory of its own under $TMPDIR; at exit, kills
# the lab ($lpid) and the X server ($xpid) if they run and removes $tmp;
# defines fail MESSAGE, which prints "FAIL NAME: MESSAGE" with the lab's
# last lines (lab.out without its HUD lines, TRACE_LINES of them, and
# lab.err) and exits 1; and checks every TOOL is installed.
sl_harness() {
  SL_HARNESS_NAME=$1
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/$2.XXXXXX") || { echo "FAIL $1: no scratch directory"; exit 1; }
  shift 2
  xpid="" lpid=""
  trap sl_harness_cleanup EXIT
  trap 'exit 1' INT TERM HUP
  local tool
  for tool in "$@"; do
    command -v "$tool" >/dev/null ||
      fail "$tool is not installed (scripts/setup.sh installs it from scripts/packages.txt)"
  done
}

sl_harness_cleanup() {
  [ -n "$lpid" ] && kill "$lpid" 2>/dev/null && wait "$lpid" 2>/dev/null
  [ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
  rm -rf "$tmp"
}

fail() {
  echo "FAIL $SL_HARNESS_NAME: $*"
  if [ -s "$tmp/lab.out" ]; then
    echo "--- lab stdout (last lines)"
    grep -v "^hud " "$tmp/lab.out" | tail -n "${TRACE_LINES:-8}"
  fi
  if [ -s "$tmp/lab.err" ]; then echo "--- lab stderr"; tail -n 8 "$tmp/lab.err"; fi
  exit 1
}
