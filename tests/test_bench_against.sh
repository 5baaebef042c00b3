#!/usr/bin/env bash
# scripts/bench-against.sh with two fake benches that print fixed frame
# times and log each call:
#   test_bench_against.sh SOURCE_DIR
# the pairs alternate their order (old new, new old, ...), the ratios and
# their median are the fakes' (8 ms against 10, 12 against 10: 0.8 and
# 1.2, median 0.8 of three pairs 0.8 0.8 1.2), a bench that prints no
# frame time or fails stops the run with exit 1 and a reason, and bad
# arguments exit 2 naming them.  Everything is written inside the test's
# directory.
set -u
src=$1
ba=$src/scripts/bench-against.sh
T=$(mktemp -d "${TMPDIR:-/tmp}/bench-against-test.XXXXXX")
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL $*"; exit 1; }
export TMPDIR=$T
# fake NAME: prints the next of its times (one per line in $T/NAME.times)
# as shading-bench --measure does, and logs "NAME MEASURE".
fake() {
  cat >"$T/$1" <<FAKE
#!/usr/bin/env bash
n=\$(wc -l <"$T/calls" 2>/dev/null || echo 0)
echo "$1 \$2" >>"$T/calls"
k=\$(grep -c "^$1 " "$T/calls")
t=\$(sed -n "\${k}p" "$T/$1.times")
[ -n "\$t" ] || exit 3
echo "lecture view 600x600: \$t ms per frame, 1.00 ms of CPU (10 frames, fake)"
FAKE
  chmod +x "$T/$1"
}
fake old; fake new
printf '10.00\n10.00\n10.00\n' >"$T/old.times"
printf '8.00\n8.00\n12.00\n' >"$T/new.times"
out=$("$ba" --pairs 3 --old "$T/old" --new "$T/new" error@600x600 2>"$T/err") ||
  fail "the run exited $?: $(cat "$T/err")"
grep -q '^error@600x600 pair 1: old 10.00 ms, new 8.00 ms, new/old 0.800$' <<<"$out" ||
  fail "pair 1: $out"
grep -q '^error@600x600 pair 3: old 10.00 ms, new 12.00 ms, new/old 1.200$' <<<"$out" ||
  fail "pair 3: $out"
grep -q '^error@600x600: new/old median 0.800, range 0.800-1.200 over 3 pairs$' <<<"$out" ||
  fail "summary: $out"
order=$(cut -d' ' -f1 "$T/calls" | tr '\n' ' ')
[ "$order" = "old new new old old new " ] || fail "the order of the runs: $order"
# A bench that prints no frame time (its times run out): exit 1, a reason.
rm -f "$T/calls"
printf '10.00\n' >"$T/old.times"
printf '8.00\n' >"$T/new.times"
"$ba" --pairs 2 --old "$T/old" --new "$T/new" error@600x600 >/dev/null 2>"$T/err"
rc=$?
[ "$rc" -eq 1 ] || fail "a failing bench: exit $rc, expected 1"
printf '#!/bin/sh\necho "nothing timed"\n' >"$T/mute"
chmod +x "$T/mute"
"$ba" --pairs 1 --old "$T/mute" --new "$T/mute" pixel >/dev/null 2>"$T/err"
rc=$?
[ "$rc" -eq 1 ] || fail "a bench with no frame time: exit $rc, expected 1"
grep -q "printed no 'ms per frame'" "$T/err" || fail "no reason given: $(cat "$T/err")"
# Bad arguments: exit 2, naming them.
for args in "--pairs 0 --old $T/old --new $T/new m" "--pairs x --old $T/old --new $T/new m" \
            "--old $T/old m" "--old $T/nothing --new $T/new m" "--old $T/old --new $T/new" \
            "--frobnicate HEAD m" "no-such-revision-here m"; do
  read -r -a argv <<<"$args"
  "$ba" "${argv[@]}" >/dev/null 2>"$T/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "'$args': exit $rc, expected 2 ($(cat "$T/err"))"
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "'$args': expected one line, got: $(cat "$T/err")"
done
echo "bench-against.sh: pairs in turns, their ratios and median, failures and bad arguments"
