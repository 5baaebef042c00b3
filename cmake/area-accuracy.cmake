# Area "accuracy" (issue 5): the double-precision lighting reference, the
# error figures, and the numerical hard cases.
target_sources(shading_core PRIVATE ${CMAKE_SOURCE_DIR}/src/reference.c)

if(SHADING_BUILD_TESTS)
  # The reference against a plain implementation; shading-render --error
  # against an independent measurement of the PNG it writes.
  sl_add_cmocka_test(reference ${CMAKE_SOURCE_DIR}/tests/test_reference.c LIBS shading_core
    ENV "SL_RENDER=$<TARGET_FILE:shading-render>")
  # Mesa's own vertex colours against the reference: needs an OSMesa context.
  sl_add_cmocka_test(mesa_vertex ${CMAKE_SOURCE_DIR}/tests/test_mesa_vertex.c
    LIBS shading_render shading_headless)
  # The numerical hard cases of the geometry: every name contains "hard"
  # (and the depth-cap test "stability"); the depth cap builds 20.9 M
  # triangles, a few seconds and about 0.7 GiB.
  sl_add_cmocka_test(hard_mesh ${CMAKE_SOURCE_DIR}/tests/test_hard_mesh.c LIBS shading_core)
endif()
