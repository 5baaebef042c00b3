#!/usr/bin/env bash
# The issue's four tries at the mark without the lesson, through the real
# grader, and the legitimate routes that must still pass:
#   test_exercise_tries.sh RENDER EXERCISES.ini
# Each try is a state saved by shading-render --save-state and edited as a
# student would; --check must exit 1 with a reason naming why.  A wider
# cutoff in spot-soft and another draw path must pass (exit 0).  The
# states go into a fresh temporary directory, removed at the end.
set -u
render=$1 file=$2
T=$(mktemp -d "${TMPDIR:-/tmp}/exercise-tries.XXXXXX") || exit 1
trap 'rm -rf "$T"' EXIT
fail=0
bad() { echo "FAIL $*"; fail=1; }

# expect NAME STATE WANT_EXIT PATTERN: --check's output matches PATTERN (grep -E).
expect() {
  local name=$1 state=$2 want=$3 pattern=$4 out rc
  out=$("$render" --exercise "$file" --check "$state" 2>&1)
  rc=$?
  echo "$name: exit $rc: $out"
  [ "$rc" -eq "$want" ] || bad "$name exits $rc, expected $want"
  grep -Eq -- "$pattern" <<<"$out" || bad "$name: expected /$pattern/ in '$out'"
}
step() { grep -n '^id = ' "$file" | grep -n "= $1\$" | cut -d: -f1; }
save() { "$render" --exercise "$file" --step "$(step "$1")" "${@:3}" --save-state "$T/$2.ini" ||
           bad "saving $2"; }

# 1. A tiny picture: the start saved, then size = 2 2.  The exercise
#    grades at its own 512 x 512, so the picture still differs.
for id in w-directional highlight gouraud-depth; do
  save "$id" "$id-start"
  sed 's/^size = .*/size = 2 2/' "$T/$id-start.ini" >"$T/$id-tiny.ini"
  grep -qx 'size = 2 2' "$T/$id-tiny.ini" || bad "no size line in the saved state"
  expect "$id at 2x2" "$T/$id-tiny.ini" 1 "^exercise=$id rmse=[1-9][0-9.]* .* pass=no named_by=state reason=..*"
done

# 2. The far point light: w kept at 1, the locked x y z moved far away.
save w-directional far
sed -i 's/^position = -1.0 1.0 1.0 1.0$/position = -1000 1000 1000 1/' "$T/far.ini"
grep -qx 'position = -1000 1000 1000 1' "$T/far.ini" || bad "the light's position line was not found"
expect "far point light" "$T/far.ini" 1 \
  'pass=no named_by=state reason=locked in this exercise: light0.position.x is -1000, the start has -1$'

# 3. The model-frame route: f f and the arrows, saved outside the exercise
#    (the window refuses those keys in it), then named as its answer.
"$render" --scene highlight --mode subdivide --depth 4 \
  --keys "ff$(printf '<left>%.0s' $(seq 18))" --save-state "$T/route.ini" || bad "saving the route"
sed -i 's/^\[view\]$/[view]\nexercise = light-stays-in-the-world/' "$T/route.ini"
expect "model-frame route" "$T/route.ini" 1 'pass=no named_by=state reason=locked in this exercise: '
# ... and in the exercise the keys are refused, so the saved state is the start's.
save light-stays-in-the-world route-in "--keys" "ff<left>"
expect "model-frame keys in the exercise" "$T/route-in.ini" 1 'reason=orbit.yaw: not yet$'

# 4. One level deeper than asked.
save gouraud-depth d6 --keys "++++++"
expect "depth 6" "$T/d6.ini" 1 'reason=depth: more than needed$'
save gouraud-depth d4 --keys "++++"
expect "depth 4" "$T/d4.ini" 1 'reason=depth: not yet$'

# Legitimate routes: a wider cutoff than the answer's in spot-soft (the
# whole sphere inside the cone either way), and another draw path.
save spot-soft wide --keys "yyyyuuuu"
expect "spot-soft, cutoff 32" "$T/wide.ini" 0 '^exercise=spot-soft rmse=.* pass=yes named_by=state$'
for path in immediate dlist; do
  save gouraud-depth "path-$path" --keys "+++++" --draw "$path"
  grep -qx "draw = $path" "$T/path-$path.ini" || bad "the state does not say draw = $path"
  expect "gouraud-depth drawn $path" "$T/path-$path.ini" 0 'pass=yes named_by=state$'
done
# Each exercise's own answer passes at any saved size.
save w-directional small --keys w --size 64x64
expect "w-directional answered at 64x64" "$T/small.ini" 0 'rmse=0.0000 max=0 pass=yes'
[ $fail -eq 0 ] && echo "ok: every try fails with its reason, the legitimate routes pass"
exit $fail
