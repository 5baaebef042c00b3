#!/usr/bin/env bash
# The README's key table lists every line of the help (generated from the
# key and mode tables), as `KEYS` | what:  check_readme_keys.sh RENDER README
set -u
render=$1 readme=$2
missing=0
rows=$("$render" --help | sed -n '/^keys (/,$p' | tail -n +2)
[ -n "$rows" ] || { echo "FAIL: --help lists no keys"; exit 1; }
while IFS= read -r line; do
  keys=$(awk -F '  +' '{print $2}' <<<"$line")
  grep -qF "| \`$keys\` |" "$readme" || { echo "README lacks the key row: | \`$keys\` |"; missing=1; }
done <<<"$rows"
[ $missing -eq 0 ] || exit 1
echo "README lists all $(wc -l <<<"$rows") key rows"
