#!/usr/bin/env bash
# windows.sh - the Windows build, made and tested on Debian: cross-builds
# freeglut, libpng and inih with mingw-w64 into a sysroot (once; reused
# while the vendored versions stay the same), builds a static
# shading-lab.exe, packs build-windows/shading-lab-windows.zip and runs the
# Wine tests (ctest -L wine) under Xvfb.
#   scripts/windows.sh [--no-test]
# SL_VENDOR: the vendored sources (default ../shared/vendor beside the
# clone, only read); SL_WINDOWS_BUILD: the build folder (build-windows).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
here=$repo
. "$repo/scripts/vendor.sh" # vendor: the vendored sources (SL_VENDOR)
out=${SL_WINDOWS_BUILD:-$repo/build-windows}
jobs=${JOBS:-2}
run_tests=1
[ "${1:-}" = --no-test ] && run_tests=0
host=x86_64-w64-mingw32
say() { echo "windows: $*"; }
t0=$(date +%s)

# --- what Debian must have: the cross compiler, Wine (wine64, and wine for
# its commands: wine, wineboot, wineserver), zlib for mingw, Xvfb, xdotool
missing=()
for p in mingw-w64 wine wine64 libz-mingw-w64-dev xvfb xdotool zip cmake pkg-config libcglm-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

fg_dsc=$vendor/debian-src/freeglut_3.4.0-1.dsc
png_dsc=$vendor/debian-src/libpng1.6_1.6.39-2+deb12u5.dsc
inih=$vendor/inih-r55
for f in "$fg_dsc" "$png_dsc" "$inih/ini.c"; do
  [ -f "$f" ] || { echo "windows: $f is missing: expected the vendored sources in $vendor (set SL_VENDOR)" >&2; exit 2; }
done

# --- the sysroot, keyed by the vendored versions and how they are built
sysroot=$out/sysroot
toolchain=$repo/cmake/toolchain-mingw64.cmake
key="$(basename "$fg_dsc") $(basename "$png_dsc") $(sha256sum "$inih/ini.c" | cut -c1-16)"
key="$key recipe=$(sed -n '/^# --- recipe begin/,/^# --- recipe end/p' "$0" | cat - "$toolchain" | sha256sum | cut -c1-16)"
# --- recipe begin
build_sysroot() {
  local src=$out/deps-src tc=(-DCMAKE_TOOLCHAIN_FILE="$toolchain" -DCMAKE_BUILD_TYPE=Release
                              -DCMAKE_INSTALL_PREFIX="$sysroot")
  rm -rf "$sysroot" "$src"
  mkdir -p "$src" "$sysroot/include" "$sysroot/lib/pkgconfig"
  # dpkg-source writes beside its output only: the vendor folder stays as it is.
  (cd "$src" && dpkg-source --no-check -x "$fg_dsc" freeglut >/dev/null &&
                dpkg-source --no-check -x "$png_dsc" libpng >/dev/null)
  say "freeglut 3.4.0 (static)"
  cmake -S "$src/freeglut" -B "$src/freeglut-build" "${tc[@]}" -DFREEGLUT_BUILD_SHARED_LIBS=OFF \
        -DFREEGLUT_BUILD_STATIC_LIBS=ON -DFREEGLUT_BUILD_DEMOS=OFF -DFREEGLUT_REPLACE_GLUT=OFF >/dev/null
  cmake --build "$src/freeglut-build" -j"$jobs" --target install >/dev/null
  say "libpng 1.6.39 (static, mingw's zlib)"
  cmake -S "$src/libpng" -B "$src/libpng-build" "${tc[@]}" -DPNG_SHARED=OFF -DPNG_STATIC=ON \
        -DPNG_EXECUTABLES=OFF -DPNG_TESTS=OFF -DZLIB_LIBRARY=/usr/$host/lib/libz.a \
        -DZLIB_INCLUDE_DIR=/usr/$host/include >/dev/null
  cmake --build "$src/libpng-build" -j"$jobs" --target install >/dev/null
  say "inih r55 (static)"
  # Debian's libinih is built with the option values r55's ini.h sets.
  $host-gcc -O2 -c "$inih/ini.c" -o "$src/ini.o"
  $host-ar rcs "$sysroot/lib/libinih.a" "$src/ini.o"
  cp "$inih/ini.h" "$sysroot/include/"
  printf 'prefix=%s\nName: inih\nDescription: inih r55\nVersion: 55\nLibs: -L${prefix}/lib -linih\nCflags: -I${prefix}/include\n' \
    "$sysroot" > "$sysroot/lib/pkgconfig/inih.pc"
  # cglm is header-only for the lab: Debian's headers, copied so that the
  # cross compiler never sees the host's /usr/include.
  cp -r /usr/include/cglm "$sysroot/include/"
  printf 'prefix=%s\nName: cglm\nDescription: cglm headers\nVersion: %s\nCflags: -I${prefix}/include\n' \
    "$sysroot" "$(pkg-config --modversion cglm)" > "$sysroot/lib/pkgconfig/cglm.pc"
  rm -rf "$src"
}
# --- recipe end
if [ "$(cat "$sysroot/.key" 2>/dev/null)" != "$key" ]; then
  say "building the sysroot in $sysroot (log: $out/sysroot.log)"
  mkdir -p "$out"
  set +e
  (set -e; build_sysroot) >"$out/sysroot.log" 2>&1
  st=$?
  set -e
  grep '^windows: ' "$out/sysroot.log" || true
  [ $st -eq 0 ] || { tail -n 20 "$out/sysroot.log" >&2; echo "windows: the sysroot failed to build" >&2; exit 1; }
  echo "$key" > "$sysroot/.key"
else
  say "sysroot up to date ($key)"
fi
t1=$(date +%s)

# --- shading-lab.exe: the window program, no headless backend on Windows
export PKG_CONFIG_LIBDIR=$sysroot/lib/pkgconfig
unset PKG_CONFIG_PATH
exe_build=$out/lab
cmake -S "$repo" -B "$exe_build" -DCMAKE_TOOLCHAIN_FILE="$toolchain" -DSL_SYSROOT="$sysroot" \
      -DCMAKE_BUILD_TYPE=Release -DSHADING_BUILD_TESTS=OFF -DSHADING_HEADLESS=none >"$out/configure.log" 2>&1 ||
  { cat "$out/configure.log" >&2; exit 1; }
grep -q "No headless GL" "$out/configure.log" &&
  say "configure left out the headless tools, as on any machine without OSMesa or EGL ($out/configure.log)"
cmake --build "$exe_build" -j"$jobs" --target shading-lab
cp "$exe_build/shading-lab.exe" "$out/shading-lab.exe"
t2=$(date +%s)

# --- the zip a student downloads: the exe, the lab's files, a README
stage=$out/zip/shading-lab
rm -rf "$out/zip" "$out/shading-lab-windows.zip"
mkdir -p "$stage"
cp "$out/shading-lab.exe" "$stage/"
cp -r "$repo/scenes" "$repo/tours" "$repo/exercises" "$stage/"
cat >"$stage/README.txt" <<TXT
shading-lab $(sed -n 's/^project(shading_lab VERSION \([0-9.]*\).*/\1/p' "$repo/CMakeLists.txt") for Windows (64-bit)

Double-click shading-lab.exe, or from a command prompt in this folder:
  shading-lab.exe --tour tours\\lecture10.ini       the guided tour (PgDn, PgUp)
  shading-lab.exe --exercise exercises\\lecture10.ini
  shading-lab.exe --help                           every option
Press h in the window for the keys; s saves lab-NNNN.png and lab-NNNN.ini
in the folder you started it from.

Needs: 64-bit Windows and an OpenGL 1.4 driver, which every Windows GPU
driver provides.  No DLL beside the exe is needed (linked statically).
Built with mingw-w64 by scripts/windows.sh; freeglut 3.4.0 (X11/MIT
licence), libpng 1.6.39 (libpng licence), zlib, inih r55 (New BSD).
TXT
(cd "$out/zip" && find shading-lab -type f | sort | zip -q -X -@ "$out/shading-lab-windows.zip")
say "packed $out/shading-lab-windows.zip ($(du -k "$out/shading-lab-windows.zip" | cut -f1) KB)"
t3=$(date +%s)

# --- the Wine tests: a Linux shading-lab of this tree to compare with
if [ $run_tests -eq 1 ]; then
  # No Mono, no Gecko, no menu entries: the lab needs none of them, and
  # their installers are most of a new prefix's time.
  export WINEPREFIX=${WINEPREFIX:-$out/wine} WINEDEBUG=-all
  export WINEDLLOVERRIDES="mscoree,mshtml,winemenubuilder.exe=d"
  if [ ! -f "$WINEPREFIX/system.reg" ]; then
    say "making the Wine prefix $WINEPREFIX"
    wineboot -i >/dev/null 2>&1 || true
    # Until every process of the new prefix has settled: one still
    # starting up once crashed into the first test's stderr.
    wineserver -w
  fi
  unset PKG_CONFIG_LIBDIR
  lin=$out/linux
  cmake -S "$repo" -B "$lin" -DCMAKE_BUILD_TYPE=Release -DSHADING_WINDOWS_EXE="$out/shading-lab.exe" \
        -DSHADING_WINE_PREFIX="$WINEPREFIX" >"$out/configure-linux.log" 2>&1 ||
    { cat "$out/configure-linux.log" >&2; exit 1; }
  cmake --build "$lin" -j"$jobs" --target shading-lab pngeq
  ctest --test-dir "$lin" -L wine --output-on-failure
fi
t4=$(date +%s)
say "times: sysroot $((t1 - t0)) s, exe $((t2 - t1)) s, zip $((t3 - t2)) s, Wine tests $((t4 - t3)) s"
