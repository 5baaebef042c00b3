# One test program per core module; each function is its own ctest test.
sl_add_cmocka_test(image test_image.c LIBS shading_core)
sl_add_cmocka_test(vec test_vec.c LIBS shading_core)
sl_add_cmocka_test(mesh test_mesh.c LIBS shading_core)
sl_add_cmocka_test(lab test_lab.c LIBS shading_core)
sl_add_cmocka_test(scene test_scene.c LIBS shading_core)
sl_add_cmocka_test(cli test_cli.c LIBS shading_core)

# Renders in-process through OSMesa against the lecture's own code.
sl_add_cmocka_test(render test_render.c LIBS shading_render shading_headless)
target_sources(test_render PRIVATE lecture_code.c)

# shading-render's command-line contract.
foreach(case counts usage runtime help)
  add_test(NAME render_cli.${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh $<TARGET_FILE:shading-render> ${case})
endforeach()

# One ctest test per line of golden_cases.txt (see its header).
add_executable(golden_check golden_check.c)
target_link_libraries(golden_check PRIVATE shading_core)
set(SL_GOLDEN_OUT ${CMAKE_BINARY_DIR}/golden-out)
function(sl_golden_test name expect args)
  add_test(NAME golden.${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh $<TARGET_FILE:shading-render>
            $<TARGET_FILE:golden_check> ${CMAKE_SOURCE_DIR}/golden_images ${SL_GOLDEN_OUT}
            ${name} ${expect} -- ${args})
  set_tests_properties(golden.${name} PROPERTIES LABELS golden)
endfunction()
sl_foreach_golden_case(sl_golden_test)
