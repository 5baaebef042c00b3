# xvfb.sh - sourced by the window tests and tools: one way to get an X server.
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
