# Issue 4 (lights): scene files (libinih), material presets, the GL-call
# text and the C export.  Included by the top-level CMakeLists after tests/.
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)

target_sources(shading_core PRIVATE
  ${CMAKE_SOURCE_DIR}/src/scene_file.c
  ${CMAKE_SOURCE_DIR}/src/materials.c
  ${CMAKE_SOURCE_DIR}/src/glcalls.c
  ${CMAKE_SOURCE_DIR}/src/export_c.c
)
target_link_libraries(shading_core PUBLIC PkgConfig::INIH)

if(SHADING_BUILD_TESTS)
  sl_add_cmocka_test(scene_file ${CMAKE_SOURCE_DIR}/tests/test_scene_file.c LIBS shading_core)
  sl_add_cmocka_test(glcalls ${CMAKE_SOURCE_DIR}/tests/test_glcalls.c LIBS shading_core)
endif()
