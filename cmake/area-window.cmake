# Area "window" (issue 3): shading-lab in a freeglut window, the compare
# view, the built-in label font, and the tests that drive a real window.

# The compare view and its label font belong to the renderer: both front
# ends draw the same sheet through them.
target_sources(shading_render PRIVATE
  ${CMAKE_SOURCE_DIR}/src/compare.c
  ${CMAKE_SOURCE_DIR}/src/text.c)

# shading-lab links freeglut and libGL, never OSMesa (DESIGN.md).
find_package(GLUT REQUIRED)
add_executable(shading-lab ${CMAKE_SOURCE_DIR}/src/main_lab.c)
target_link_libraries(shading-lab PRIVATE shading_render GLUT::GLUT OpenGL::GL)

if(SHADING_BUILD_TESTS)
  sl_add_cmocka_test(lab_keys ${CMAKE_SOURCE_DIR}/tests/window/test_lab_keys.c LIBS shading_core)
  sl_add_cmocka_test(compare ${CMAKE_SOURCE_DIR}/tests/window/test_compare.c
    LIBS shading_render shading_headless)

  add_executable(wincmp ${CMAKE_SOURCE_DIR}/tests/window/wincmp.c)
  target_link_libraries(wincmp PRIVATE shading_core)

  # Real-window tests: each starts its own Xvfb, drives shading-lab with
  # xdotool, captures the window with xwd and compares it with
  # shading-render's image of the same key sequence.
  set(SL_WINDOW_CASES
    keys-default keys-modes keys-depth keys-arrows keys-polygon keys-lights keys-reset
    flat-roundtrip depth-cap compare save quit-q quit-esc resize hud-help valgrind)
  foreach(case ${SL_WINDOW_CASES})
    add_test(NAME window.${case}
      COMMAND ${CMAKE_SOURCE_DIR}/tests/window/window_test.sh ${case}
              $<TARGET_FILE:shading-lab> $<TARGET_FILE:shading-render> $<TARGET_FILE:wincmp>
              ${CMAKE_BINARY_DIR}/window-out)
    set_tests_properties(window.${case} PROPERTIES LABELS window TIMEOUT 180)
  endforeach()
  set_tests_properties(window.valgrind PROPERTIES LABELS "window;valgrind" TIMEOUT 400)
endif()
