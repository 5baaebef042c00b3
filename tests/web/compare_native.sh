#!/usr/bin/env bash
# The browser's picture against the native one, case by case:
#   compare_native.sh CASES SHADING_RENDER OUT_DIR
# CASES has a case a line, "name | shading-render arguments" (# comments).
# Each case is drawn natively (SHADING_RENDER -o) and in headless Chromium
# (scripts/web.sh --render), compared by web/compare.js, and printed as a
# row: name, RMSE, share of pixels off by more than 2 levels (%), largest
# difference, and "ok" within the bound of docs/design.md's web port (RMSE
# at most 1.5 levels, at most 0.2% of pixels off by more than 2), else
# "OVER".  A case written "~name | ..." is known to differ (what the page
# cannot do yet, cases.txt says why): its row is printed with "known" and
# does not fail the run.  Exit 0 when every other case is ok, 1 otherwise.
set -u
cases=$1 native=$2 out=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
# The cases name the repository's files by relative paths (tours/...).
cd "$here" || exit 1
bad=0
printf '%-32s %7s %8s %4s  %s\n' case rmse 'off>2 %' max verdict
while IFS='|' read -r name args; do
  name=${name//[[:space:]]/}
  case $name in ''|'#'*) continue ;; esac
  known=false
  if [ "${name#\~}" != "$name" ]; then known=true; name=${name#\~}; fi
  read -r -a argv <<<"$args"
  if ! "$native" "${argv[@]}" -o "$out/$name.native.png" 2>"$out/$name.native.err"; then
    printf '%-32s native render failed: %s\n' "$name" "$(head -c 200 "$out/$name.native.err")"
    $known || bad=1; continue
  fi
  if ! "$here/scripts/web.sh" --render "$out/$name.web.png" -- "${argv[@]}" 2>"$out/$name.web.err" >/dev/null; then
    printf '%-32s web render failed%s: %s\n' "$name" "$($known && echo ' (known)')" \
      "$(tail -n 2 "$out/$name.web.err" | head -c 200)"
    $known || bad=1; continue
  fi
  line=$(node "$here/web/compare.js" "$out/$name.native.png" "$out/$name.web.png") || { bad=1; continue; }
  rmse=${line#rmse=}; rmse=${rmse%% *}
  off=${line#*off2=}; off=${off%% *}
  max=${line#*max=}; max=${max%% *}
  verdict=ok
  if ! awk -v r="$rmse" -v o="$off" 'BEGIN { exit !(r <= 1.5 && o <= 0.2) }'; then
    if $known; then verdict=known; else verdict=OVER; bad=1; fi
  fi
  printf '%-32s %7s %8s %4s  %s\n' "$name" "$rmse" "$off" "$max" "$verdict"
done <"$cases"
exit $bad
