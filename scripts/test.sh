#!/usr/bin/env bash
# The README's second command: set everything up, build, run every test.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
build=${BUILD_DIR:-$here/build}
# The browser's tests (label web) run in their own leg below.
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -LE web "$@"
. "$here/scripts/vendor.sh" # vendor: the vendored sources (SL_VENDOR)

# The browser build (build/web, by scripts/web.sh, which installs
# Emscripten and headless Chromium when missing) and its tests in the page
# (ctest -L web: the build, the gl4es patches' checks, --keys, tour and
# exercise parity with the native program, the pictures against native).
# WEB=0 skips it; WEB=1 requires it.  It needs the vendored gl4es and
# inih: without them, and WEB unset, it is skipped with a line saying so.
if [ "${WEB:-}" = 1 ] || { [ "${WEB:-}" != 0 ] && [ -f "$vendor/gl4es-17f0894.tar.gz" ]; }; then
  cmake -S "$here" -B "$build" -DSHADING_WEB_TESTS=ON >/dev/null
  SL_VENDOR=$vendor ctest --test-dir "$build" --output-on-failure -L web "$@"
elif [ "${WEB:-}" != 0 ]; then
  echo "web: skipped: no vendored gl4es in $vendor (set SL_VENDOR, or WEB=1 to require the leg)"
fi

# The Windows build: shading-lab.exe cross-built with mingw-w64, zipped,
# and its Wine tests (ctest -L wine in build-windows/linux); the sysroot is
# kept between runs.  WINDOWS=0 skips it; WINDOWS=1 requires it.  It needs
# the vendored sources (../shared/vendor beside the clone, or SL_VENDOR):
# without them, and WINDOWS unset, it is skipped with a line saying so.
if [ "${WINDOWS:-}" = 1 ] || { [ "${WINDOWS:-}" != 0 ] && [ -d "$vendor/debian-src" ]; }; then
  SL_VENDOR=$vendor "$here/scripts/windows.sh"
elif [ "${WINDOWS:-}" != 0 ]; then
  echo "windows: skipped: no vendored sources in $vendor (set SL_VENDOR, or WINDOWS=1 to require the leg)"
fi

# The same suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (SHADING_SANITIZE=ON, Debug) in its own directory; SANITIZE=0 skips it.
# The valgrind tests are left out there: valgrind cannot run ASan binaries.
# tests/lsan.supp holds the GL driver's own leaks, each explained.  The
# window tests run with leak detection off: when shading-lab closes its X
# display, libGL unloads Mesa's DRI driver, and the blocks the driver
# never frees are then reported from an "unknown module" that no
# suppression can name (window.valgrind checks shading-lab's leaks with
# whole stacks instead); ASan and UBSan still check every access.
if [ "${SANITIZE:-1}" != 0 ]; then
  asan=${ASAN_BUILD_DIR:-$here/build-asan}
  cmake -S "$here" -B "$asan" -DCMAKE_BUILD_TYPE=Debug -DSHADING_SANITIZE=ON >/dev/null
  cmake --build "$asan" -j"$(nproc)"
  export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # intercept_tls_get_addr=0: GCC 12's sanitizer runtime takes a dynamic
  # TLS block that happens to start 16 bytes into a page for a pre-2.25
  # glibc header, reads a bogus range from the two words before it, and
  # LeakSanitizer's tracer then dies with SIGSEGV at exit ("Tracer caught
  # signal 11", no leak reported).  Where Mesa's llvmpipe threads put
  # their TLS decides it, so it struck one scene (attenuation, d4) every
  # time on a fresh machine.  Without the interceptor LSan still scans
  # every thread's static TLS; dynamic TLS is Mesa's, not ours.
  asan_common=intercept_tls_get_addr=0
  ASAN_OPTIONS=detect_leaks=1:$asan_common \
    ctest --test-dir "$asan" --output-on-failure -j"$(nproc)" -LE 'valgrind|window' "$@"
  ASAN_OPTIONS=detect_leaks=0:$asan_common \
    ctest --test-dir "$asan" --output-on-failure -j"$(nproc)" -L window -LE valgrind "$@"
fi
