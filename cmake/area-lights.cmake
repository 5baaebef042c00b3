# Issue 4 (lights): scene files (libinih), material presets, the GL-call
# text and the C export.  Included by the top-level CMakeLists after tests/.
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)

target_sources(shading_core PRIVATE
  ${CMAKE_SOURCE_DIR}/src/scene_file.c
  ${CMAKE_SOURCE_DIR}/src/materials.c
  ${CMAKE_SOURCE_DIR}/src/glcalls.c
  ${CMAKE_SOURCE_DIR}/src/export_c.c
  ${CMAKE_SOURCE_DIR}/src/lab_lights.c
)
target_link_libraries(shading_core PUBLIC PkgConfig::INIH)
# The panel drawer issues GL calls: it belongs to the renderer.
target_sources(shading_render PRIVATE ${CMAKE_SOURCE_DIR}/src/glcalls_draw.c)

if(SHADING_BUILD_TESTS)
  sl_add_cmocka_test(scene_file ${CMAKE_SOURCE_DIR}/tests/test_scene_file.c LIBS shading_core)
  sl_add_cmocka_test(glcalls ${CMAKE_SOURCE_DIR}/tests/test_glcalls.c LIBS shading_core)
  sl_add_cmocka_test(glcalls_draw ${CMAKE_SOURCE_DIR}/tests/test_glcalls_draw.c
    LIBS shading_render shading_headless)
  sl_add_cmocka_test(lab_lights ${CMAKE_SOURCE_DIR}/tests/test_lab_lights.c LIBS shading_core)
  # Every preset and scene file against GL's equation at the vertex (0,0,1).
  sl_add_cmocka_test(lights_equation ${CMAKE_SOURCE_DIR}/tests/test_lights_equation.c
    LIBS shading_render shading_headless)

  # An exported program builds (headless and GLUT), runs and draws what
  # shading-render draws: one test per state, plus negative controls.
  add_executable(export_compare ${CMAKE_SOURCE_DIR}/tests/export_compare.c)
  target_link_libraries(export_compare PRIVATE shading_core)
  set(SL_EXPORT_CASES
    "spot-subdivide-d3|--scene spot --mode subdivide --depth 3 --rotate 20,30"
    "lecture-flat|--scene lecture --mode flat --rotate 20,30"
    "lecture-interpolate-320x200|--mode interpolate --size 320x200 --rotate 10,-40"
    "two-lights-line|--scene two-lights --mode subdivide --depth 2 --polygon line"
    "attenuation-d4|--scene attenuation --mode subdivide --depth 4"
    "color-material|--scene color-material --mode subdivide --depth 3"
    "fan-flat|--scene fan --mode flat"
    "fan-smooth|--scene fan --mode interpolate --rotate 30,20"
    "norm-nonuniform-rescale|--scene norm-nonuniform-rescale --mode subdivide --depth 3"
    "sphere-normals-flat|--scene sphere-normals-flat --mode subdivide --depth 2 --rotate 20,30"
    "file-brass-local-viewer|--scene ${CMAKE_SOURCE_DIR}/scenes/brass-local-viewer.ini --mode subdivide --depth 4"
    "file-every-key-300x260|--scene ${CMAKE_SOURCE_DIR}/scenes/every-key.ini --mode subdivide --depth 4 --rotate 10,70 --size 300x260"
    "neg-rotate-1deg|--scene spot --mode subdivide --depth 3 --rotate 20,30|--scene spot --mode subdivide --depth 3 --rotate 21,30"
    "neg-light-off|--scene two-lights --mode subdivide --depth 3|--scene directional --mode subdivide --depth 3"
  )
  foreach(case ${SL_EXPORT_CASES})
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    separate_arguments(args UNIX_COMMAND "${args}")
    list(LENGTH parts n)
    set(extra)
    if(n GREATER 2)
      list(GET parts 2 other)
      separate_arguments(other UNIX_COMMAND "${other}")
      set(extra --expect-fail -- ${args} -- ${other})
    else()
      set(extra -- ${args})
    endif()
    add_test(NAME export.${name}
      COMMAND ${CMAKE_SOURCE_DIR}/tests/test_export.sh $<TARGET_FILE:shading-render>
              $<TARGET_FILE:export_compare> ${CMAKE_BINARY_DIR}/export-out ${name} ${extra})
  endforeach()

  # Bad scene files through shading-render: exit 2, one line naming the
  # file and line, nothing drawn, an existing output file untouched.
  add_test(NAME scene_file.cli_bad_files_exit_2
    COMMAND ${CMAKE_SOURCE_DIR}/tests/test_scene_cli.sh $<TARGET_FILE:shading-render>
            ${CMAKE_BINARY_DIR}/scene-cli-out ${CMAKE_BINARY_DIR}/shading-lab)
endif()
