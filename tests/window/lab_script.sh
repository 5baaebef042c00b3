#!/usr/bin/env bash
# scripts/lab.sh (the README's first command) builds the two programs it
# runs, not the test suite:  lab_script.sh SOURCE_DIR
# cmake and the programs are stand-ins on PATH and in BUILD_DIR that log
# how they were called; no package is installed (dpkg-query answers for
# every package) and nothing outside the scratch directory is touched.
set -u
src=$1
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shading-labsh.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bin" "$tmp/build"
cat >"$tmp/bin/cmake" <<'STUB'
#!/bin/sh
echo "cmake $*" >>"$LOG"
STUB
cat >"$tmp/bin/dpkg-query" <<'STUB'
#!/bin/sh
printf 'install ok installed'
STUB
for p in shading-render shading-lab; do
  printf '#!/bin/sh\necho "%s $*" >>"$LOG"\n' "$p" >"$tmp/build/$p"
done
chmod +x "$tmp/bin/"* "$tmp/build/"*
export LOG=$tmp/log
env -u DISPLAY PATH="$tmp/bin:$PATH" BUILD_DIR="$tmp/build" OUT_DIR="$tmp/out" \
  "$src/scripts/lab.sh" >"$tmp/stdout" 2>&1 || { cat "$tmp/stdout"; echo "FAIL: lab.sh failed"; exit 1; }
build_line=$(grep '^cmake --build' "$tmp/log")
echo "lab.sh ran: $build_line"
case $build_line in
  *"--target shading-lab shading-render"*) ;;
  *) echo "FAIL: lab.sh builds more than the lab's programs: $build_line"; exit 1 ;;
esac
grep -q '^shading-render ' "$tmp/log" || { echo "FAIL: without a display lab.sh rendered nothing"; exit 1; }
echo "PASS lab.sh builds shading-lab and shading-render only"
