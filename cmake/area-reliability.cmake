# Reliability (issue 7): fuzz targets and their ctest replays, bad-input
# tests, the key flood, valgrind, golden determinism runs and the EGL
# headless backend.  See docs/reliability.md.

set(SL_FUZZ_TARGETS keys cli png)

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
