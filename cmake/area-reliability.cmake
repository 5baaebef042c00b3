# Reliability (issue 7): fuzz targets and their ctest replays, bad-input
# tests, the key flood, valgrind, golden determinism runs and the EGL
# headless backend.  See docs/reliability.md.

set(SL_FUZZ_TARGETS keys cli png scene)

# --- libFuzzer targets: only in a clang build made by scripts/fuzz.sh,
# which puts -fsanitize=fuzzer-no-link,address,undefined into CMAKE_C_FLAGS
# so the core itself carries coverage counters. ---
option(SHADING_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz.sh)" OFF)
if(SHADING_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADING_FUZZ needs clang (libFuzzer): configure with CC=clang")
  endif()
  foreach(t ${SL_FUZZ_TARGETS})
    add_executable(fuzz_${t} ${CMAKE_SOURCE_DIR}/fuzz/fuzz_${t}.c)
    target_link_libraries(fuzz_${t} PRIVATE shading_core)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

if(SHADING_BUILD_TESTS)
  # --- Replays: every corpus file (seeds and crash inputs alike) through the
  # same LLVMFuzzerTestOneInput, built with the normal compiler.  In the
  # sanitizer build these replays run under ASan and UBSan too. ---
  foreach(t ${SL_FUZZ_TARGETS})
    add_executable(fuzz_replay_${t} ${CMAKE_SOURCE_DIR}/fuzz/replay_main.c
                                    ${CMAKE_SOURCE_DIR}/fuzz/fuzz_${t}.c)
    target_link_libraries(fuzz_replay_${t} PRIVATE shading_core)
    add_test(NAME fuzz.replay.${t}
      COMMAND fuzz_replay_${t} ${CMAKE_SOURCE_DIR}/fuzz/corpus/${t})
    set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS "fuzz")
  endforeach()
endif()

if(SHADING_BUILD_TESTS)
  # --- Bad input: one ctest test per line of tests/badinput/cases.txt. ---
  add_executable(badinput_mkpng ${CMAKE_SOURCE_DIR}/tests/badinput/mkpng.c)
  target_link_libraries(badinput_mkpng PRIVATE PNG::PNG)
  set(_bi_table ${CMAKE_SOURCE_DIR}/tests/badinput/cases.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_bi_table})
  file(STRINGS ${_bi_table} _bi_lines)
  foreach(line ${_bi_lines})
    if(line MATCHES "^[ \t]*#" OR line MATCHES "^[ \t]*$")
      continue()
    endif()
    if(NOT line MATCHES "^([^|]+)\\|([^|]+)\\|([^|]+)\\|(.+)$")
      message(FATAL_ERROR "tests/badinput/cases.txt: cannot read line: ${line}")
    endif()
    string(STRIP "${CMAKE_MATCH_1}" _bi_name)
    string(STRIP "${CMAKE_MATCH_2}" _bi_exit)
    string(STRIP "${CMAKE_MATCH_3}" _bi_needle)
    string(STRIP "${CMAKE_MATCH_4}" _bi_args)
    separate_arguments(_bi_args UNIX_COMMAND "${_bi_args}")
    add_test(NAME badinput.${_bi_name}
      COMMAND ${CMAKE_SOURCE_DIR}/tests/badinput/run.sh $<TARGET_FILE:shading-render>
              $<TARGET_FILE:golden_check> $<TARGET_FILE:badinput_mkpng>
              ${_bi_name} ${_bi_exit} ${_bi_needle} ${_bi_args})
    set_tests_properties(badinput.${_bi_name} PROPERTIES LABELS "badinput" TIMEOUT 60
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()

if(SHADING_BUILD_TESTS)
  # --- Floods: 10 000 random keys through the handler and a mesh cache. ---
  sl_add_cmocka_test(flood ${CMAKE_SOURCE_DIR}/tests/test_flood.c LIBS shading_core)
endif()

# --- The EGL backend beside OSMesa: shading-render-egl is the same
# main_render.c linked with headless_egl.c, libEGL and glvnd's libOpenGL
# (never with libOSMesa: DESIGN.md), and the golden cases run through it
# too (label "egl").  When EGL is the primary backend, shading-render is
# that build already. ---
if(EGL_FOUND AND NOT SHADING_HEADLESS STREQUAL "egl")
  add_library(shading_headless_egl STATIC ${CMAKE_SOURCE_DIR}/src/headless_egl.c)
  target_include_directories(shading_headless_egl PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(shading_headless_egl PUBLIC shading_render PkgConfig::EGL)
  add_executable(shading-render-egl ${CMAKE_SOURCE_DIR}/src/main_render.c)
  target_link_libraries(shading-render-egl PRIVATE shading_render shading_headless_egl)
  set(SL_EGL_RENDER shading-render-egl)
elseif(SHADING_HEADLESS STREQUAL "egl")
  set(SL_EGL_RENDER shading-render)
endif()

if(SHADING_BUILD_TESTS)
  # --- Golden cases again: through the EGL backend (label "egl") and under
  # four llvmpipe configurations (label "determinism"), from the case
  # table through sl_foreach_golden_case (cmake/testing.cmake). ---
  function(sl_golden_reliability_tests _gc_name _gc_expect _gc_args)
    if(SL_EGL_RENDER)
      add_test(NAME golden-egl.${_gc_name}
        COMMAND ${CMAKE_SOURCE_DIR}/tests/golden.sh $<TARGET_FILE:${SL_EGL_RENDER}>
                $<TARGET_FILE:golden_check> ${CMAKE_SOURCE_DIR}/golden_images
                ${CMAKE_BINARY_DIR}/golden-out-egl ${_gc_name} ${_gc_expect} -- ${_gc_args})
      set_tests_properties(golden-egl.${_gc_name} PROPERTIES LABELS "egl")
      # The FBO target (headless_egl.c says why it is not the default):
      # within the tolerance, not exact.
      add_test(NAME golden-egl-fbo.${_gc_name}
        COMMAND ${CMAKE_SOURCE_DIR}/tests/golden.sh $<TARGET_FILE:${SL_EGL_RENDER}>
                $<TARGET_FILE:golden_check> ${CMAKE_SOURCE_DIR}/golden_images
                ${CMAKE_BINARY_DIR}/golden-out-egl-fbo ${_gc_name} ${_gc_expect} -- ${_gc_args})
      set_tests_properties(golden-egl-fbo.${_gc_name} PROPERTIES LABELS "egl"
                           ENVIRONMENT "SL_EGL_TARGET=fbo")
    endif()
    add_test(NAME golden-determinism.${_gc_name}
      COMMAND ${CMAKE_SOURCE_DIR}/tests/golden_determinism.sh ${CMAKE_SOURCE_DIR}/tests/golden.sh
              $<TARGET_FILE:shading-render> $<TARGET_FILE:golden_check>
              ${CMAKE_SOURCE_DIR}/golden_images ${CMAKE_BINARY_DIR}/golden-out-determinism
              ${_gc_name} ${_gc_expect} -- ${_gc_args})
    set_tests_properties(golden-determinism.${_gc_name} PROPERTIES LABELS "determinism")
  endfunction()
  sl_foreach_golden_case(sl_golden_reliability_tests)
endif()

if(SHADING_BUILD_TESTS AND NOT SHADING_SANITIZE)
  # --- valgrind memcheck over shading-render: every mode, and depth 6
  # (81 920 triangles) through the default path and the immediate one.
  # Not in the sanitizer build: valgrind cannot run ASan binaries. ---
  set(_vg_cases
    "flat|--mode flat"
    "interpolate|--mode interpolate --polygon line"
    "subdivide-d2|--mode subdivide --depth 2 --rotate 20,30"
    "subdivide-d6|--mode subdivide --depth 6 --rotate 20,30"
    "subdivide-d6-immediate|--mode subdivide --depth 6 --draw immediate"
    "reference|--mode reference --scene highlight"
    "error|--mode error --scene highlight")
  foreach(c ${_vg_cases})
    string(REGEX MATCH "^([^|]*)\\|(.*)$" _ "${c}")
    set(_vg_name ${CMAKE_MATCH_1})
    separate_arguments(_vg_args UNIX_COMMAND "${CMAKE_MATCH_2}")
    add_test(NAME valgrind.render-${_vg_name}
      COMMAND ${CMAKE_SOURCE_DIR}/tests/valgrind_render.sh $<TARGET_FILE:shading-render>
              ${CMAKE_SOURCE_DIR}/tests/valgrind.supp --size 96x96 ${_vg_args})
    set_tests_properties(valgrind.render-${_vg_name} PROPERTIES LABELS "valgrind" TIMEOUT 600)
  endforeach()
  # The EGL backend too, into its pbuffer and into its FBO.
  if(SL_EGL_RENDER AND NOT SL_EGL_RENDER STREQUAL "shading-render")
    foreach(_vg_target pbuffer fbo)
      add_test(NAME valgrind.render-egl-${_vg_target}
        COMMAND ${CMAKE_SOURCE_DIR}/tests/valgrind_render.sh $<TARGET_FILE:${SL_EGL_RENDER}>
                ${CMAKE_SOURCE_DIR}/tests/valgrind.supp --size 96x96 --mode subdivide --depth 4)
      set_tests_properties(valgrind.render-egl-${_vg_target} PROPERTIES LABELS "valgrind;egl"
                           TIMEOUT 600 ENVIRONMENT "SL_EGL_TARGET=${_vg_target}")
    endforeach()
  endif()
endif()

if(SHADING_BUILD_TESTS)
  # --- A shorter burst through the real window under Xvfb (shading-lab
  # and wincmp are the window area's targets). ---
  add_test(NAME flood.window
    COMMAND ${CMAKE_SOURCE_DIR}/tests/flood_window.sh $<TARGET_FILE:shading-lab>
            $<TARGET_FILE:shading-render> $<TARGET_FILE:wincmp> ${CMAKE_BINARY_DIR}/flood-out 200 7)
  set_tests_properties(flood.window PROPERTIES LABELS "window;flood" TIMEOUT 300)
endif()
