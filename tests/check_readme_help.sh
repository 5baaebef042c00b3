#!/usr/bin/env bash
# The README's "shading-render" section shows --help's options as they
# are (everything before the key list, which check_readme_keys.sh checks):
#   check_readme_help.sh RENDER README
set -u
render=$1 readme=$2
want=$("$render" --help | sed '/^keys (/,$d' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}')
got=$(awk '/^## shading-render$/{s=1; next} s==1 && /^```$/{if (in_block) exit; in_block=1; next} in_block' "$readme" |
      sed -e :a -e '/^\n*$/{$d;N;ba' -e '}')
[ -n "$got" ] || { echo "FAIL: README has no code block under '## shading-render'"; exit 1; }
if [ "$want" != "$got" ]; then
  echo "FAIL: README's shading-render block differs from --help (- README, + --help):"
  diff <(printf '%s\n' "$got") <(printf '%s\n' "$want") | head -20
  exit 1
fi
echo "README shows --help's $(printf '%s\n' "$want" | wc -l) lines"
