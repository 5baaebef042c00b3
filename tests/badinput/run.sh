#!/usr/bin/env bash
# One bad-input case (tests/badinput/cases.txt):
#   run.sh RENDER CHECK MKPNG NAME EXIT NEEDLE PROG ARGS...
# PROG is "render" (shading-render), "check" (golden_check) or
# "render-nobody" (shading-render as user nobody, for a read-only
# directory).  "@T@" in ARGS is a fresh temporary directory; a fixture
# named there (@T@/empty.ini, @T@/truncated.png, ...) is made on demand.
# shading-render always gets "-o @T@/keep.png" first unless the case
# names its own -o.  The case passes when:
#   - the exit status is EXIT (so no crash: a signal is 128+N);
#   - the message (stderr, or stdout when stderr is empty) is exactly one
#     line, at most 400 characters, containing NEEDLE (with @T@ expanded);
#   - keep.png and readonly.png still hold what they held, and no other
#     file appeared or vanished in @T@ (no partial or temporary file).
# Exit 77 (ctest: skipped) when a case cannot be set up here.
set -u
render=$1 check=$2 mkpng=$3 name=$4 want=$5 needle=$6 prog=$7
shift 7
T=$(mktemp -d "${TMPDIR:-/tmp}/badinput.XXXXXX")
trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
fail() { echo "FAIL $name: $*"; exit 1; }

fixture() {
  local f=$T/$1
  [ -e "$f" ] && return 0
  case $1 in
  keep.png) printf 'precious\n' >"$f" ;;
  readonly.png) printf 'precious, read-only\n' >"$f"; chmod 0444 "$f" ;;
  dir.png) mkdir "$f" ;;
  rodir) mkdir "$f"; chmod 0555 "$f" ;;
  missing) ;;                                   # never made
  # Scene files.
  empty.ini) : >"$f" ;;
  binary.ini) head -c 4096 /dev/urandom >"$f"; printf '\0\1\2\377' >>"$f" ;;
  nul.ini) printf '[material]\ndiffuse = 1 1\0 1 1\n' >"$f" ;;
  huge.ini) truncate -s 3G "$f" ;;              # sparse: no disk, 3 GiB to read
  truncated.ini) printf '[light0]\nposition = 0 0 1 0\ndiffuse = 1 0.5' >"$f" ;;  # cut mid-value
  truncated-header.ini) printf '[light0]\nposition = 0 0 1 0\n[mater' >"$f" ;;
  longline.ini) { printf '[material]\ndiffuse = '; head -c 102400 /dev/zero | tr '\0' '1'; printf '\n'; } >"$f" ;;
  # Tour files: one step, and one bad key on line 4.
  tour-one-step.ini) printf '[step]\nslides = 3\ncaption = one\n' >"$f" ;;
  tour-unknown-key.ini) printf '[step]\nslides = 3\ncaption = one\ncolour = red\n' >"$f" ;;
  tour-bad-mode.ini) printf '[step]\nslides = 3\ncaption = one\nmode = gouraud\n' >"$f" ;;
  tour-bad-depth.ini) printf '[step]\nslides = 3\ncaption = one\ndepth = 9\n' >"$f" ;;
  # Saved states: a bad [view] value on line 3 (state_file.h).
  view-bad-mode.ini) printf '[light0]\n[view]\nmode = gouraud\n' >"$f" ;;
  view-bad-depth.ini) printf '[light0]\n[view]\ndepth = 11\n' >"$f" ;;
  view-bad-rotate.ini) printf '[light0]\n[view]\nrotate = 30 nan\n' >"$f" ;;
  view-bad-size.ini) printf '[light0]\n[view]\nsize = 0 480\n' >"$f" ;;
  view-bad-material.ini) printf '[light0]\n[view]\nmaterial = unobtainium\n' >"$f" ;;
  view-unknown-key.ini) printf '[light0]\n[view]\nzoom = 2\n' >"$f" ;;
  view-twice.ini) printf '[view]\nmode = flat\nmode = flat\n' >"$f" ;;
  light-enabled-bad.ini) printf '[model]\n[light0]\nenabled = sometimes\n' >"$f" ;;
  # Exercise files (exercise.h): one good exercise, and one bad key each.
  ex-one.ini) printf '[exercise]\nid = a\nslides = 3\nprompt = p\nanswer = 3\nallow = mode\nrmse = 0.5\nmax = 8\n' >"$f" ;;
  ex-unknown-key.ini) printf '[exercise]\nid = a\ncolour = red\n' >"$f" ;;
  ex-bad-mode.ini) fixture ex-one.ini; { cat "$T/ex-one.ini"; printf 'mode = gouraud\n'; } >"$f" ;;
  ex-bad-answer.ini) printf '[exercise]\nid = a\nslides = 3\nprompt = p\nanswer = c\nrmse = 0.5\nmax = 8\n' >"$f" ;;
  ex-bad-rmse.ini) printf '[exercise]\nrmse = lots\n' >"$f" ;;
  state-flat.ini) printf '[light0]\n[view]\nmode = flat\n' >"$f" ;;
  # PNG files: the same 32x24 picture in several pixel formats.
  img.png) "$mkpng" rgb8 32 24 "$f" ;;
  img16.png) "$mkpng" rgb16 32 24 "$f" ;;
  imgrgba.png) "$mkpng" rgba8 32 24 "$f" ;;
  imggrey.png) "$mkpng" grey8 32 24 "$f" ;;
  other-size.png) "$mkpng" rgb8 33 24 "$f" ;;
  truncated.png) fixture img.png; head -c $(($(wc -c <"$T/img.png") / 2)) "$T/img.png" >"$f" ;;
  notpng.png) printf 'this is a text file, not a PNG\n' >"$f" ;;
  empty.png) : >"$f" ;;
  out|out.png|out.jpg|out.ini|*.out) ;;         # outputs: never pre-made
  *) fail "unknown fixture $1" ;;
  esac
}

args=()
for a in "$@"; do
  while [[ $a =~ @T@/([A-Za-z0-9._-]+) ]]; do
    fixture "${BASH_REMATCH[1]}" || fail "fixture ${BASH_REMATCH[1]}"
    a=${a/@T@/$T}
  done
  args+=("${a//@T@/$T}")
done
needle=${needle//@T@/$T}
fixture keep.png
fixture readonly.png

own_output=false
for a in "${args[@]}"; do
  # --check grades a state and writes nothing: it takes no -o.
  case $a in -o|--output|--output=*|--check|--check=*) own_output=true ;; esac
done
case $prog in
render|render-nobody)
  $own_output || args=(-o "$T/keep.png" "${args[@]}")
  cmd=("$render" "${args[@]}")
  if [ "$prog" = render-nobody ]; then
    # As root every write succeeds, so the read-only directory is tried
    # as nobody; as another user the directory is read-only already.
    if [ "$(id -u)" -eq 0 ]; then
      command -v setpriv >/dev/null || { echo "SKIP $name: setpriv missing"; exit 77; }
      chmod 0755 "$T"
      cmd=(setpriv --reuid=nobody --regid=nogroup --clear-groups "${cmd[@]}")
      setpriv --reuid=nobody --regid=nogroup --clear-groups test -x "$render" ||
        { echo "SKIP $name: nobody cannot run $render"; exit 77; }
    fi
  fi ;;
check) cmd=("$check" "${args[@]}") ;;
*) fail "unknown program $prog" ;;
esac

before=$(cd "$T" && find . | sort; md5sum keep.png readonly.png)
"${cmd[@]}" >"$T.stdout" 2>"$T.stderr"
rc=$?
after=$(cd "$T" && find . | sort; md5sum keep.png readonly.png)
msgfile=$T.stderr
[ -s "$msgfile" ] || msgfile=$T.stdout
msg=$(cat "$msgfile")
lines=$(wc -l <"$msgfile")
rm -f "$T.stdout" "$T.stderr"

echo "exit $rc: $msg"
[ "$rc" -lt 128 ] || fail "crashed (signal $((rc - 128)))"
[ "$rc" -eq "$want" ] || fail "exit $rc, expected $want"
[ "$lines" -eq 1 ] || fail "message is $lines lines, expected exactly one"
[ "${#msg}" -le 400 ] || fail "message is ${#msg} characters long, expected at most 400"
[[ $msg == *"$needle"* ]] || fail "message does not contain '$needle'"
[ "$before" = "$after" ] || fail "files changed: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | tr '\n' ' ')"
echo "ok $name"
