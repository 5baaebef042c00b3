# Area "bench" (issue 6): speed against error.  shading-bench is run by
# scripts/bench.sh, not by ctest (speed is shown by figures, never by
# timed tests); --depth auto's model is core code with its own tests.
target_sources(shading_core PRIVATE ${CMAKE_SOURCE_DIR}/src/depth_auto.c)

add_library(shading_bench_util STATIC ${CMAKE_SOURCE_DIR}/bench/bench_util.c)
target_include_directories(shading_bench_util PUBLIC ${CMAKE_SOURCE_DIR}/bench ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_bench_util PUBLIC shading_render shading_headless)

add_executable(shading-bench ${CMAKE_SOURCE_DIR}/bench/shading_bench.c)
target_link_libraries(shading-bench PRIVATE shading_bench_util)
# The image error needs the accuracy area's reference module; without it
# the image columns are NaN (the silhouette distance needs only geometry).
set(SL_BENCH_REFERENCE OFF)
if(EXISTS ${CMAKE_SOURCE_DIR}/include/shading/reference.h AND
   EXISTS ${CMAKE_SOURCE_DIR}/src/reference.c)
  set(SL_BENCH_REFERENCE ON)
  target_compile_definitions(shading-bench PRIVATE SL_BENCH_HAVE_REFERENCE=1)
endif()

if(SHADING_BUILD_TESTS)
  sl_add_cmocka_test(depth_auto ${CMAKE_SOURCE_DIR}/tests/test_depth_auto.c
    LIBS shading_bench_util)
  if(SL_BENCH_REFERENCE)
    target_compile_definitions(test_depth_auto PRIVATE SL_BENCH_HAVE_REFERENCE=1)
  endif()
  # The one command's reduced run, as a smoke test: it must finish and
  # write the CSV with the documented columns (no figure is judged).
  add_test(NAME bench.quick-csv-columns
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/bench.sh --check $<TARGET_FILE:shading-bench>
            ${CMAKE_BINARY_DIR}/bench-quick)
endif()
