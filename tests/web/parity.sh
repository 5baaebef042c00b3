#!/usr/bin/env bash
# What the page says equals what the native program says, for the lab's
# text outputs (scripts/web.sh --run):
#   parity.sh SHADING_RENDER OUT_DIR
#  - a --keys replay's final state (--save-state) is the same file;
#  - an exercise's verdict (--check) is the same lines and exit status,
#    for a state that fails it and one that passes;
#  - a tour step's state is the same file;
#  - the help (--help) is the same text but for the page's line on what it
#    draws differently.
# Exit 0 when all agree; each disagreement is printed with both sides.
set -u
native=$1 out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
web="$here/scripts/web.sh"
mkdir -p "$out"
cd "$here" || exit 1
bad=0
same() { # name native-file web-file
  if cmp -s "$2" "$3"; then echo "ok $1"; else echo "FAIL $1:"; diff "$2" "$3" | head -n 10; bad=1; fi
}
keys='3++<right><right><down>lt<s-left>f'
"$native" --keys "$keys" --save-state "$out/keys.native.ini"
"$web" --run -- --keys "$keys" --save-state "$out/keys.web.ini" || bad=1
same keys_replay_state "$out/keys.native.ini" "$out/keys.web.ini"

"$native" --tour tours/lecture10.ini --step 7 --save-state "$out/tour.native.ini"
"$web" --run -- --tour tours/lecture10.ini --step 7 --save-state "$out/tour.web.ini" || bad=1
same tour_step_state "$out/tour.native.ini" "$out/tour.web.ini"

# Exercise 1 (w-directional): its start fails, its answer (the key w)
# passes.  The verdict and exit status must agree; the RMSE figures come
# from each renderer's own pictures, so they are printed, not compared.
"$native" --exercise exercises/lecture10.ini --step 1 --save-state "$out/ex1-start.ini"
"$native" --exercise exercises/lecture10.ini --step 1 --keys w --save-state "$out/ex1-answer.ini"
for state in ex1-start ex1-answer; do
  for side in native web; do
    if [ $side = native ]; then run=("$native"); else run=("$web" --run --); fi
    "${run[@]}" --exercise exercises/lecture10.ini --step 1 --check "$out/$state.ini" >"$out/check-$state.$side.txt"
    echo "status $?" >>"$out/check-$state.$side.txt"
    echo "  $side: $(tr '\n' ' ' <"$out/check-$state.$side.txt")"
    sed -E 's/ (rmse|max)=[^ ]*//g' "$out/check-$state.$side.txt" >"$out/verdict-$state.$side.txt"
  done
  same "exercise_check_$state" "$out/verdict-$state.native.txt" "$out/verdict-$state.web.txt"
done

# The help is the window's in both, and the page's has one line more: what
# it draws differently (lab.c, SL_HELP_BROWSER_NOTE).  Shift+Tab's row
# names C-Tab natively only (lab.c, SL_BACK_TAB_KEYS: X11 drops Shift+Tab,
# a browser keeps Ctrl+Tab for its own tabs).
"$native" --help | sed 's/^  Tab S-Tab C-Tab   /  Tab S-Tab         /' >"$out/help.native.txt"
"$web" --run -- --help >"$out/help.web.txt" || bad=1
note='the page draws through WebGL'
if ! grep -q "$note" "$out/help.web.txt"; then echo "FAIL help_browser_note: the page's --help has no '$note' line"; bad=1
elif grep -q "$note" "$out/help.native.txt"; then echo "FAIL help_browser_note: the native --help has the page's line"; bad=1
else
  grep -v "$note" "$out/help.web.txt" >"$out/help.web-less.txt"
  same help_browser_note "$out/help.native.txt" "$out/help.web-less.txt"
fi
exit $bad
