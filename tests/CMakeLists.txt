# Every test of the lab is registered here.  Each cmocka test function is
# its own ctest test "<module>.<function>", so a failure names what broke;
# table-driven families (goldens, bad input, exports, valgrind) are read
# through one parser, sl_foreach_case.
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
set(SL_SRC ${CMAKE_SOURCE_DIR})
set(SL_TESTS ${CMAKE_CURRENT_SOURCE_DIR})

# --- helpers -------------------------------------------------------------

# One cmocka program; one ctest test per cmocka_unit_test*(name ...) entry
# of its source.  The names are read from the source, so the table in the
# C file is the only list; the runner refuses a name it does not know, so
# a stale ctest entry fails instead of running nothing.
function(sl_add_cmocka_test module source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS;ENV;SOURCES" ${ARGN})
  set(target test_${module})
  add_executable(${target} ${source} ${ARG_SOURCES})
  target_include_directories(${target} PRIVATE ${SL_TESTS})
  target_link_libraries(${target} PRIVATE PkgConfig::CMOCKA ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE
    SL_SOURCE_DIR="${SL_SRC}" SL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  file(STRINGS ${source} lines REGEX "cmocka_unit_test[a-z_]*\\([A-Za-z0-9_]+")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set(count 0)
  foreach(line ${lines})
    string(REGEX MATCHALL "cmocka_unit_test[a-z_]*\\([A-Za-z0-9_]+" hits "${line}")
    foreach(hit ${hits})
      string(REGEX REPLACE ".*\\(" "" name "${hit}")
      add_test(NAME ${module}.${name} COMMAND ${target} ${name})
      if(ARG_LABELS)
        set_tests_properties(${module}.${name} PROPERTIES LABELS "${ARG_LABELS}")
      endif()
      if(ARG_ENV)
        set_tests_properties(${module}.${name} PROPERTIES ENVIRONMENT "${ARG_ENV}")
      endif()
      math(EXPR count "${count}+1")
    endforeach()
  endforeach()
  if(count EQUAL 0)
    message(FATAL_ERROR "${source}: no cmocka_unit_test entries found")
  endif()
endfunction()

# The one parser of the case tables: calls <callback>(field0 field1 ...)
# for each line of FILE (or each element of LINES) that is not blank or
# a '#' comment.  A line is fields separated by '|', each stripped; the
# last field is the rest of the line (it may hold '|' only when the table
# says so through MAX).  A line with fewer than MIN fields stops the
# configure step with the file and the line.
function(sl_foreach_case callback)
  cmake_parse_arguments(ARG "" "FILE;MIN;MAX" "LINES" ${ARGN})
  if(ARG_FILE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARG_FILE})
    file(STRINGS ${ARG_FILE} lines)
    set(where ${ARG_FILE})
  else()
    set(lines ${ARG_LINES})
    set(where "a case list in tests/CMakeLists.txt")
  endif()
  foreach(line ${lines})
    if(line MATCHES "^[ \t]*#" OR line MATCHES "^[ \t]*$")
      continue()
    endif()
    set(fields)
    set(rest "${line}")
    set(n 1)
    while(TRUE)
      if(ARG_MAX AND n EQUAL ARG_MAX)
        break()
      endif()
      string(FIND "${rest}" "|" bar)
      if(bar LESS 0)
        break()
      endif()
      string(SUBSTRING "${rest}" 0 ${bar} head)
      math(EXPR after "${bar}+1")
      string(SUBSTRING "${rest}" ${after} -1 rest)
      string(STRIP "${head}" head)
      list(APPEND fields "${head}")
      math(EXPR n "${n}+1")
    endwhile()
    string(STRIP "${rest}" rest)
    list(APPEND fields "${rest}")
    list(LENGTH fields got)
    if(ARG_MIN AND got LESS ARG_MIN)
      message(FATAL_ERROR "${where}: expected ${ARG_MIN} fields separated by '|': ${line}")
    endif()
    cmake_language(CALL ${callback} ${fields})
  endforeach()
endfunction()

# --- unit tests: one program per module ----------------------------------
sl_add_cmocka_test(image core/image/test_image.c LIBS shading_core SOURCES sl_fixture.c)
sl_add_cmocka_test(png core/image/test_png.c LIBS shading_core SOURCES sl_fixture.c)
sl_add_cmocka_test(golden_compare core/image/test_golden_compare.c LIBS shading_core SOURCES sl_fixture.c)
sl_add_cmocka_test(file_write core/image/test_file_write.c LIBS shading_core SOURCES sl_fixture.c)
# The fsync check bites: the same test built against a writer that ignores
# fsync's failure must fail (WILL_FAIL), since it renames the file anyway.
set(SL_NO_FSYNC_C ${CMAKE_BINARY_DIR}/generated/file_write_no_fsync.c)
add_custom_command(OUTPUT ${SL_NO_FSYNC_C}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${SL_SRC}/src/core/image/file_write.c -DOUTPUT=${SL_NO_FSYNC_C}
          -P ${SL_TESTS}/core/image/no_fsync_mutant.cmake
  DEPENDS ${SL_SRC}/src/core/image/file_write.c ${SL_TESTS}/core/image/no_fsync_mutant.cmake
  VERBATIM)
add_executable(test_file_write_no_fsync core/image/test_file_write.c sl_fixture.c ${SL_NO_FSYNC_C})
target_include_directories(test_file_write_no_fsync PRIVATE ${SL_TESTS})
target_link_libraries(test_file_write_no_fsync PRIVATE PkgConfig::CMOCKA shading_core)
target_compile_definitions(test_file_write_no_fsync PRIVATE
  SL_SOURCE_DIR="${SL_SRC}" SL_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_test(NAME file_write.a_writer_ignoring_fsync_fails_the_test
  COMMAND test_file_write_no_fsync fsync_failure_keeps_target)
set_tests_properties(file_write.a_writer_ignoring_fsync_fails_the_test PROPERTIES WILL_FAIL TRUE)
# The same four failures through shading-render -o: exit 1, one line.
add_test(NAME file_write.os_step_failures_exit_1
  COMMAND ${SL_TESTS}/core/image/write_fail_cli.sh $<TARGET_FILE:shading-render>)
sl_add_cmocka_test(vec core/math/test_vec.c LIBS shading_core)
sl_add_cmocka_test(pow_lanes core/math/test_pow_lanes.c LIBS shading_core)
sl_add_cmocka_test(ini_lines core/formats/test_ini_lines.c LIBS shading_core)
sl_add_cmocka_test(mesh core/geom/test_mesh.c LIBS shading_core)
sl_add_cmocka_test(mesh_variants core/geom/test_mesh_variants.c LIBS shading_core)
sl_add_cmocka_test(mesh_slide61 core/geom/test_mesh_slide61.c LIBS shading_core)
sl_add_cmocka_test(mesh_adaptive core/geom/test_mesh_adaptive.c LIBS shading_core)
sl_add_cmocka_test(lab core/lab/test_lab.c LIBS shading_core)
sl_add_cmocka_test(scene core/scene/test_scene.c LIBS shading_core)
sl_add_cmocka_test(cli core/formats/test_cli.c LIBS shading_core)
sl_add_cmocka_test(scene_file core/formats/test_scene_file.c LIBS shading_core)
sl_add_cmocka_test(state_file core/formats/test_state_file.c LIBS shading_core)
sl_add_cmocka_test(panel core/lab/test_panel.c LIBS shading_core)
sl_add_cmocka_test(plate core/lab/test_plate.c LIBS shading_core)
sl_add_cmocka_test(glcalls core/codegen/test_glcalls.c LIBS shading_core)
sl_add_cmocka_test(lab_lights core/lab/keys/test_lab_lights.c LIBS shading_headless)
sl_add_cmocka_test(lab_keys window/test_lab_keys.c LIBS shading_core)
# Floods: 10 000 random keys through the handler and a mesh cache.
sl_add_cmocka_test(lab_lessons core/lab/keys/test_lab_lessons.c LIBS shading_core)
# The selected light's keys name it; the HUD names the selection.
sl_add_cmocka_test(light_named core/lab/keys/test_light_named.c LIBS shading_core)
# Keys whose lesson cannot show say why, or pick what shows it.
sl_add_cmocka_test(lessons_show core/lab/keys/test_lessons_show.c LIBS shading_core)
sl_add_cmocka_test(flood core/lab/test_flood.c LIBS shading_core)
# The numerical hard cases of the geometry: every name contains "hard"
# (and the depth-cap test "stability"); the depth cap builds 20.9 M
# triangles, a few seconds and about 0.7 GiB.
sl_add_cmocka_test(hard_mesh core/geom/test_hard_mesh.c LIBS shading_core)
# The reference against a plain implementation; shading-render --error
# against an independent measurement of the PNG it writes.
sl_add_cmocka_test(reference core/light/test_reference.c LIBS shading_core
  ENV "SL_RENDER=$<TARGET_FILE:shading-render>")
# The fast reference image against the plain one, threads and row order;
# the error figures and heat map from one pass.
sl_add_cmocka_test(reference_fast core/light/test_reference_fast.c LIBS shading_core)
# The specular power's certificate (reference.c): the fast image built
# with every approximated lane lit again by pow, and with the power made
# worse by 1e-3 and its bound grown to match, is still the plain image;
# with that worse power and no recheck it is not (WILL_FAIL).
foreach(mutant IN ITEMS every_lane_rechecked skewed_power_rechecked skewed_power_unchecked)
  set(target test_reference_${mutant})
  add_executable(${target} core/light/test_reference_fast.c ${SL_SRC}/src/core/light/reference.c)
  target_include_directories(${target} PRIVATE ${SL_TESTS})
  target_link_libraries(${target} PRIVATE PkgConfig::CMOCKA shading_core)
  set_source_files_properties(${SL_SRC}/src/core/light/reference.c TARGET_DIRECTORY ${target}
    PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ftree-vectorize")
  add_test(NAME reference_fast.${mutant} COMMAND ${target} fast_image_is_the_plain_image)
endforeach()
target_compile_definitions(test_reference_every_lane_rechecked PRIVATE
  SL_REFERENCE_RECHECK_EVERY_LANE)
target_compile_definitions(test_reference_skewed_power_rechecked PRIVATE
  SL_REFERENCE_POW_SKEW=1e-3)
target_compile_definitions(test_reference_skewed_power_unchecked PRIVATE
  SL_REFERENCE_POW_SKEW=1e-3 SL_REFERENCE_NO_RECHECK)
set_tests_properties(reference_fast.skewed_power_unchecked PROPERTIES WILL_FAIL TRUE)
sl_add_cmocka_test(error_map core/light/test_error_map.c LIBS shading_core)

# In-process renders through the headless context.
sl_add_cmocka_test(render gl/test_render.c LIBS shading_headless SOURCES lecture_code.c)
# Back-face culling: the rule, and culled images differ only on the outline.
sl_add_cmocka_test(cull gl/test_cull.c LIBS shading_headless)
sl_add_cmocka_test(adaptive_frame gl/test_adaptive_frame.c LIBS shading_headless)
# The per-pixel views' cache: cached equals fresh, every key field counts.
sl_add_cmocka_test(pixel_views gl/test_pixel_views.c LIBS shading_headless)
# The browser's coverage from a colour mask against the depth buffer's.
sl_add_cmocka_test(readback_mask gl/test_readback_mask.c LIBS shading_headless)
sl_add_cmocka_test(mesh_variants_gl gl/test_mesh_variants_gl.c LIBS shading_headless)
# Mesa's own vertex colours against the reference.
sl_add_cmocka_test(mesa_vertex gl/test_mesa_vertex.c LIBS shading_headless SOURCES mesa_probe.c)
# Random scenes through the renderer, Mesa against the reference
# (docs/accuracy.md: SL_DIFF_SCENES=10000 for the long run).
sl_add_cmocka_test(mesa_diff gl/test_mesa_diff.c LIBS shading_headless SOURCES mesa_probe.c)
sl_add_cmocka_test(glcalls_draw gl/test_glcalls_draw.c LIBS shading_headless)
sl_add_cmocka_test(text gl/test_text.c LIBS shading_headless)
# The panel's text against the calls the renderer makes: the link wraps
# each GL function the executor calls, so the test records them.
sl_add_cmocka_test(calls_record gl/test_calls_record.c LIBS shading_headless)
target_link_options(test_calls_record PRIVATE
  "LINKER:--wrap=glViewport"
  "LINKER:--wrap=glScissor"
  "LINKER:--wrap=glClearColor"
  "LINKER:--wrap=glClear"
  "LINKER:--wrap=glMatrixMode"
  "LINKER:--wrap=glLoadIdentity"
  "LINKER:--wrap=glOrtho"
  "LINKER:--wrap=glFrustum"
  "LINKER:--wrap=glEnable"
  "LINKER:--wrap=glDisable"
  "LINKER:--wrap=glDepthFunc"
  "LINKER:--wrap=glFrontFace"
  "LINKER:--wrap=glCullFace"
  "LINKER:--wrap=glShadeModel"
  "LINKER:--wrap=glPolygonMode"
  "LINKER:--wrap=glLightModelfv"
  "LINKER:--wrap=glLightModeli"
  "LINKER:--wrap=glLightfv"
  "LINKER:--wrap=glLightf"
  "LINKER:--wrap=glMaterialfv"
  "LINKER:--wrap=glMaterialf"
  "LINKER:--wrap=glColorMaterial"
  "LINKER:--wrap=glColor4fv"
  "LINKER:--wrap=glTranslatef"
  "LINKER:--wrap=glRotatef"
  "LINKER:--wrap=glScalef"
  "LINKER:--wrap=glClipPlane"
  "LINKER:--wrap=glBegin"
  "LINKER:--wrap=glEnd"
  "LINKER:--wrap=sl_gl_mesh_draw"
  "LINKER:--wrap=sl_gl_mesh_draw_compiled"
)
# Light frames and the cut-open sphere, drawn.
sl_add_cmocka_test(frames gl/test_frames.c LIBS shading_headless)
sl_add_cmocka_test(panel_draw gl/test_panel_draw.c LIBS shading_headless)
# Every preset and scene file against GL's equation at the vertex (0,0,1).
sl_add_cmocka_test(lights_equation core/light/test_lights_equation.c LIBS shading_headless)
sl_add_cmocka_test(compare window/test_compare.c LIBS shading_headless)
# The window's overlays laid out (layout.h, core); the compare grid is compare.c's.
sl_add_cmocka_test(font core/ui/test_font.c LIBS shading_core)
sl_add_cmocka_test(hud core/ui/test_hud.c LIBS shading_headless)
sl_add_cmocka_test(layout_sizes core/ui/test_layout_sizes.c LIBS shading_core)
# The mouse as keys, the window's own keys, --depth auto following the size.
sl_add_cmocka_test(mouse core/lab/test_mouse.c LIBS shading_core)
# The guided tour: tours/lecture10.ini covers every lesson, each step loads
# and renders; shading-render --all writes the figures and their captions.
sl_add_cmocka_test(tour core/lab/test_tour.c LIBS shading_headless
  ENV "SL_RENDER=$<TARGET_FILE:shading-render>")
# Exercises: exercises/lecture10.ini loads, starts and targets, the keys,
# the locks, bad files, the flags, and grading drawn headless and side by side.
sl_add_cmocka_test(exercise core/lab/test_exercise.c LIBS shading_headless)
# The contract: every field outside allow locked and named, answers within
# allow, the window's refusals, feedback, the hints' numbers, and the
# window's verdict equal to --check's for every exercise of the starter set.
sl_add_cmocka_test(exercise_contract core/lab/test_exercise_contract.c LIBS shading_headless)
# Every exercise of the starter set through shading-render --check: its
# target passes, the default state and its start fail.
add_test(NAME exercise.cli_targets_pass_defaults_fail
  COMMAND ${SL_TESTS}/test_exercise_cli.sh $<TARGET_FILE:shading-render>
          ${SL_SRC}/exercises/lecture10.ini)
set_tests_properties(exercise.cli_targets_pass_defaults_fail PROPERTIES TIMEOUT 300)
# The issue's four tries (2x2, the far point light, the model-frame route,
# depth 6) fail with their reasons; a wider cutoff and another draw path pass.
add_test(NAME exercise.tries_fail_with_their_reason
  COMMAND ${SL_TESTS}/test_exercise_tries.sh $<TARGET_FILE:shading-render>
          ${SL_SRC}/exercises/lecture10.ini)
# scripts/bench-against.sh, two builds' frame times in turns: with fake benches.
add_test(NAME bench.against_pairs_in_turns
  COMMAND ${SL_TESTS}/test_bench_against.sh ${SL_SRC})
# scripts/grade.sh, the README's CI example: a class's table and exit status.
add_test(NAME exercise.grade_script_grades_a_class
  COMMAND ${SL_TESTS}/test_grade_script.sh $<TARGET_FILE:shading-render> ${SL_SRC})
# --depth auto's model (core code) against measured errors.
sl_add_cmocka_test(depth_auto core/state/test_depth_auto.c LIBS shading_bench_util)
sl_add_cmocka_test(camera_view core/scene/test_camera_view.c LIBS shading_bench_util)

# The layers of src/ (docs/design.md "Shape"): no file includes from a
# layer above, no ring of modules, and every export in its own header
# (read from the objects, so the check runs after the libraries build).
add_test(NAME layers.no_include_from_above
  COMMAND ${SL_TESTS}/check_layers.sh ${SL_SRC} ${CMAKE_BINARY_DIR})
# ... and each fault planted in a copy of src/ fails it.
add_test(NAME layers.catches_planted_faults
  COMMAND ${SL_TESTS}/check_layers_plants.sh ${SL_SRC} ${CMAKE_BINARY_DIR})
# Once the frame's call list is built, running it asks core nothing.
add_test(NAME layers.executor_asks_core_nothing
  COMMAND ${SL_TESTS}/check_executor.sh ${CMAKE_BINARY_DIR})

# --- shading-render's command-line contract ------------------------------
foreach(case counts usage runtime help stdout links)
  add_test(NAME render_cli.${case}
    COMMAND ${SL_TESTS}/render_cli.sh $<TARGET_FILE:shading-render> ${case})
endforeach()

# --stats names what was drawn (the fan's counts, both depths, the compared
# mode, line mode under --error).
foreach(case fan-counts fan-per-pixel-modes depth-drawn compared error-line-mode light-angle)
  add_test(NAME stats_cli.${case}
    COMMAND ${SL_TESTS}/stats_cli.sh $<TARGET_FILE:shading-render> ${case})
endforeach()

# The README's key table lists every row of the key and mode tables.
add_test(NAME readme.lists_every_key
  COMMAND ${SL_TESTS}/check_readme_keys.sh $<TARGET_FILE:shading-render> ${SL_SRC}/README.md)
# ... and shows --help's options as they are.
add_test(NAME readme.shows_the_help
  COMMAND ${SL_TESTS}/check_readme_help.sh $<TARGET_FILE:shading-render> ${SL_SRC}/README.md)

# --- goldens: one ctest test per line of golden_cases.txt (see its header),
# in four families: the primary renderer, the EGL backend into its pbuffer
# (exact) and its FBO (within tolerance: platform/headless_egl.c says why
# it is not the default), and four llvmpipe configurations (determinism).
add_executable(golden_check golden_check.c)
target_link_libraries(golden_check PRIVATE shading_core)
# A failed comparison's page (expected, actual, diff and the figures).
add_test(NAME golden.failure_page
  COMMAND ${SL_TESTS}/render_cli.sh $<TARGET_FILE:shading-render> golden-page
          $<TARGET_FILE:golden_check>)
set_tests_properties(golden.failure_page PROPERTIES LABELS "golden")
# scripts/update-goldens.sh remakes the goldens from the parsed table.
add_test(NAME golden.update_script_remakes_goldens
  COMMAND ${SL_TESTS}/check_update_goldens.sh ${SL_SRC} ${CMAKE_BINARY_DIR}
          $<TARGET_FILE:golden_check>)
set_tests_properties(golden.update_script_remakes_goldens PROPERTIES LABELS "golden")

function(sl_golden_family prefix render out labels)
  cmake_parse_arguments(ARG "" "RUNNER;ENV" "SKIP" ${ARGN})
  set(runner ${SL_TESTS}/golden.sh)
  if(ARG_RUNNER)
    set(runner ${ARG_RUNNER} ${SL_TESTS}/golden.sh)
  endif()
  function(sl__golden_case head args)
    separate_arguments(args UNIX_COMMAND "${args}")
    set(expect)
    if(head MATCHES "^!([^ >]+)[ ]*>[ ]*(.+)$")
      set(name ${CMAKE_MATCH_1})
      set(expect --expect-fail ${CMAKE_MATCH_2})
    else()
      set(name ${head})
    endif()
    if(name IN_LIST ARG_SKIP)
      return()
    endif()
    if(prefix STREQUAL "golden" AND NOT expect)
      # scripts/update-goldens.sh renders these: the table parsed once, here.
      list(JOIN args "\t" joined)
      file(APPEND ${CMAKE_BINARY_DIR}/golden_cases.tsv "${name}\t${joined}\n")
    endif()
    add_test(NAME ${prefix}.${name}
      COMMAND ${runner} $<TARGET_FILE:${render}> $<TARGET_FILE:golden_check>
              ${SL_SRC}/golden_images ${out} ${name} ${expect} -- ${args})
    set_tests_properties(${prefix}.${name} PROPERTIES LABELS "${labels}")
    if(ARG_ENV)
      set_tests_properties(${prefix}.${name} PROPERTIES ENVIRONMENT "${ARG_ENV}")
    endif()
  endfunction()
  if(prefix STREQUAL "golden")
    file(WRITE ${CMAKE_BINARY_DIR}/golden_cases.tsv "")
  endif()
  sl_foreach_case(sl__golden_case FILE ${SL_TESTS}/golden_cases.txt MIN 2 MAX 2)
endfunction()

sl_golden_family(golden shading-render ${CMAKE_BINARY_DIR}/golden-out golden)
if(SL_EGL_RENDER)
  sl_golden_family(golden-egl ${SL_EGL_RENDER} ${CMAKE_BINARY_DIR}/golden-out-egl egl)
  # Not flat-line-r20_30: in line mode the silhouette edges shared by a
  # front and a back face are drawn twice at depths equal but for
  # rounding (each face walks the edge its own way), and which face's flat
  # colour wins is the rasterizer's.  llvmpipe decides these ties one way
  # in a framebuffer object and the other in its window-system buffers
  # (OSMesa, the pbuffer): 34 pixels of one edge, max 130 levels, since
  # the camera's depth range (near 1, far 20).  Not the depth format: a
  # DEPTH24_STENCIL8 renderbuffer, the pbuffer's, gave the same 34 pixels.
  # Every other golden, line mode included, is the same on all three.
  sl_golden_family(golden-egl-fbo ${SL_EGL_RENDER} ${CMAKE_BINARY_DIR}/golden-out-egl-fbo egl
    ENV "SL_EGL_TARGET=fbo" SKIP flat-line-r20_30)
endif()
sl_golden_family(golden-determinism shading-render ${CMAKE_BINARY_DIR}/golden-out-determinism
  determinism RUNNER ${SL_TESTS}/golden_determinism.sh)

# --- the C export: an exported program builds (headless and GLUT), runs and
# draws what shading-render draws; one test per state, plus negative
# controls ("name | args | other args": the two must differ). ---
add_executable(export_compare export_compare.c)
target_link_libraries(export_compare PRIVATE shading_core)
function(sl__export_case name args)
  separate_arguments(args UNIX_COMMAND "${args}")
  if(ARGC GREATER 2)
    separate_arguments(other UNIX_COMMAND "${ARGV2}")
    set(extra --expect-fail -- ${args} -- ${other})
  else()
    set(extra -- ${args})
  endif()
  add_test(NAME export.${name}
    COMMAND ${SL_TESTS}/test_export.sh $<TARGET_FILE:shading-render>
            $<TARGET_FILE:export_compare> ${CMAKE_BINARY_DIR}/export-out ${name} ${extra})
endfunction()
sl_foreach_case(sl__export_case MIN 2 LINES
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
  "file-brass-local-viewer|--scene ${SL_SRC}/scenes/brass-local-viewer.ini --mode subdivide --depth 4"
  "file-every-key-300x260|--scene ${SL_SRC}/scenes/every-key.ini --mode subdivide --depth 4 --rotate 10,70 --size 300x260"
  "perspective-spot|--scene spot --mode subdivide --depth 3 --rotate 20,30 --keys v"
  "perspective-wide-320x200|--scene attenuation --mode interpolate --size 320x200 --keys v"
  "pitch-eye-frame|--scene spot --mode subdivide --depth 3 --light-frame eye --keys }}}}"
  "clip-model-frame|--scene point --mode subdivide --depth 3 --rotate 30,40 --light-frame model --keys W"
  "neg-rotate-1deg|--scene spot --mode subdivide --depth 3 --rotate 20,30|--scene spot --mode subdivide --depth 3 --rotate 21,30"
  "neg-pitch-5deg|--scene spot --mode subdivide --depth 3 --keys }}}}|--scene spot --mode subdivide --depth 3 --keys }}}"
  "neg-perspective|--scene spot --mode subdivide --depth 3 --keys v|--scene spot --mode subdivide --depth 3"
  "neg-light-frame|--scene spot --mode subdivide --depth 3 --rotate 20,30 --light-frame model|--scene spot --mode subdivide --depth 3 --rotate 20,30"
  "neg-light-off|--scene two-lights --mode subdivide --depth 3|--scene directional --mode subdivide --depth 3")
# The camera's yaw (keys ] and [): one call each, with the keys last,
# because CMake's list splitting counts square brackets, and after an
# unmatched ']' it no longer splits the rest of a list at ';'.
sl__export_case(orbit-point-local-viewer
  "--scene ${SL_SRC}/scenes/brass-local-viewer.ini --mode subdivide --depth 3 --keys ]]]]]]}}}}")
sl__export_case(orbit-perspective-spot-tall-200x300
  "--scene spot --mode subdivide --depth 3 --size 200x300 --keys v]]]]]]]]]}}}}}}")
sl__export_case(orbit-model-frame-rotated
  "--scene two-lights --mode subdivide --depth 3 --rotate 20,40 --light-frame model --keys v]]]]]]}}}}")
sl__export_case(orbit-fan-perspective "--scene fan --mode flat --keys v]]]]]]}}}}")
# The template every export is cut from, compiled as it is (and its fan
# branch) with -Wpedantic, and its default state drawn.
foreach(case builds-sphere builds-fan draws-default)
  add_test(NAME export_template.${case}
    COMMAND ${SL_TESTS}/test_export_template.sh ${SL_SRC}/src/core/codegen/export/lab_program.c
            $<TARGET_FILE:shading-render> $<TARGET_FILE:export_compare>
            ${CMAKE_BINARY_DIR}/export-template-out ${case})
endforeach()

# A saved state reopens exactly: shading-render --save-state, then --scene
# of it, gives the same PNG byte for byte and the same text, for every
# preset and keys that change each part of the state.
add_test(NAME state_file.cli_round_trip
  COMMAND ${SL_TESTS}/test_state_cli.sh $<TARGET_FILE:shading-render>
          ${CMAKE_BINARY_DIR}/state-cli-out)
set_tests_properties(state_file.cli_round_trip PROPERTIES TIMEOUT 300)
# r returns to the state the lab was opened in (flags, a saved state).
add_test(NAME reset.returns_to_the_opened_state
  COMMAND ${SL_TESTS}/test_reset_cli.sh $<TARGET_FILE:shading-render>
          ${CMAKE_BINARY_DIR}/reset-cli-out)

# Files saved by an earlier lab (saved/make.sh made them, with the picture
# each drew) still open and draw the same: one test per line of
# saved/cases.txt, "name | draw or grade | arguments" (saved/check.sh).
set(SL_SAVED ${SL_TESTS}/saved)
function(sl__saved_case name kind args)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME saved.${name}
    COMMAND ${SL_SAVED}/check.sh $<TARGET_FILE:shading-render> $<TARGET_FILE:golden_check>
            ${SL_SAVED}/files ${CMAKE_BINARY_DIR}/saved-out ${name} ${kind} -- ${args})
  set_tests_properties(saved.${name} PROPERTIES LABELS "saved")
endfunction()
sl_foreach_case(sl__saved_case FILE ${SL_SAVED}/cases.txt MIN 3 MAX 3)
# Negative controls: a state drawn one degree off, and a solved state's
# grade expected of an unsolved one, must fail the check.
add_test(NAME saved.catches_a_changed_picture
  COMMAND ${SL_SAVED}/check.sh $<TARGET_FILE:shading-render> $<TARGET_FILE:golden_check>
          ${SL_SAVED}/files ${CMAKE_BINARY_DIR}/saved-out-neg state-subdivide-keys draw
          --expect-fail -- --scene state-subdivide-keys.ini --rotate 1,0)
add_test(NAME saved.catches_a_changed_grade
  COMMAND ${SL_SAVED}/check.sh $<TARGET_FILE:shading-render> $<TARGET_FILE:golden_check>
          ${SL_SAVED}/files ${CMAKE_BINARY_DIR}/saved-out-neg grade-exercise-solved grade
          --expect-fail -- --exercise exercises.ini --check state-exercise-unsolved.ini)
set_tests_properties(saved.catches_a_changed_picture saved.catches_a_changed_grade
  PROPERTIES LABELS "saved")

# Bad scene files through shading-render: exit 2, one line naming the
# file and line, nothing drawn, an existing output file untouched.
add_test(NAME scene_file.cli_bad_files_exit_2
  COMMAND ${SL_TESTS}/test_scene_cli.sh $<TARGET_FILE:shading-render>
          ${CMAKE_BINARY_DIR}/scene-cli-out $<TARGET_FILE:shading-lab>)

# --- bad input: one ctest test per line of badinput/cases.txt,
# "name | exit | needle | program args". ---
add_executable(badinput_mkpng badinput/mkpng.c)
target_link_libraries(badinput_mkpng PRIVATE PNG::PNG)
function(sl__badinput_case name exit needle args)
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME badinput.${name}
    COMMAND ${SL_TESTS}/badinput/run.sh $<TARGET_FILE:shading-render>
            $<TARGET_FILE:golden_check> $<TARGET_FILE:badinput_mkpng>
            ${name} ${exit} ${needle} ${args})
  set_tests_properties(badinput.${name} PROPERTIES LABELS "badinput" TIMEOUT 60
                       SKIP_RETURN_CODE 77)
endfunction()
sl_foreach_case(sl__badinput_case FILE ${SL_TESTS}/badinput/cases.txt MIN 4 MAX 4)

# --- fuzz replays: every corpus file (seeds and crash inputs alike)
# through the same LLVMFuzzerTestOneInput, built with the normal compiler;
# in the sanitizer build they run under ASan and UBSan too. ---
foreach(t ${SL_FUZZ_TARGETS})
  add_executable(fuzz_replay_${t} ${SL_SRC}/fuzz/replay_main.c ${SL_SRC}/fuzz/fuzz_${t}.c)
  target_link_libraries(fuzz_replay_${t} PRIVATE shading_core)
  add_test(NAME fuzz.replay.${t} COMMAND fuzz_replay_${t} ${SL_SRC}/fuzz/corpus/${t})
  set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS "fuzz")
endforeach()

# --- valgrind memcheck over shading-render: every mode, and depth 6
# (81 920 triangles) through the default path and the immediate one.
# Not in the sanitizer build: valgrind cannot run ASan binaries. ---
if(NOT SHADING_SANITIZE)
  function(sl__valgrind_case name args)
    separate_arguments(args UNIX_COMMAND "${args}")
    add_test(NAME valgrind.render-${name}
      COMMAND ${SL_TESTS}/valgrind_render.sh $<TARGET_FILE:shading-render>
              ${SL_TESTS}/valgrind.supp --size 96x96 ${args})
    set_tests_properties(valgrind.render-${name} PROPERTIES LABELS "valgrind" TIMEOUT 600)
  endfunction()
  sl_foreach_case(sl__valgrind_case MIN 2 LINES
    "flat|--mode flat"
    "interpolate|--mode interpolate --polygon line"
    "subdivide-d2|--mode subdivide --depth 2 --rotate 20,30"
    "subdivide-d6|--mode subdivide --depth 6 --rotate 20,30"
    "subdivide-d6-immediate|--mode subdivide --depth 6 --draw immediate"
    "reference|--mode reference --scene highlight"
    "error|--mode error --scene highlight"
    "adaptive|--mode subdivide --subdivision adaptive --scene highlight --rotate 20,30 --keys <right>")
  # The EGL backend too, into its pbuffer and into its FBO.
  if(SL_EGL_RENDER AND NOT SL_EGL_RENDER STREQUAL "shading-render")
    foreach(_vg_target pbuffer fbo)
      add_test(NAME valgrind.render-egl-${_vg_target}
        COMMAND ${SL_TESTS}/valgrind_render.sh $<TARGET_FILE:${SL_EGL_RENDER}>
                ${SL_TESTS}/valgrind.supp --size 96x96 --mode subdivide --depth 4)
      set_tests_properties(valgrind.render-egl-${_vg_target} PROPERTIES LABELS "valgrind;egl"
                           TIMEOUT 600 ENVIRONMENT "SL_EGL_TARGET=${_vg_target}")
    endforeach()
  endif()
endif()

# --- the benchmark's reduced run, as a smoke test: it must finish and
# write the CSV with the documented columns (no figure is judged). ---
add_test(NAME bench.quick-csv-columns
  COMMAND ${SL_SRC}/scripts/bench.sh --check $<TARGET_FILE:shading-bench>
          ${CMAKE_BINARY_DIR}/bench-quick)

# --- real-window tests: each starts its own Xvfb, drives shading-lab with
# xdotool, captures the window with xwd and compares it with
# shading-render's image of the same key sequence. ---
add_executable(wincmp window/wincmp.c)
target_link_libraries(wincmp PRIVATE shading_core)
foreach(case keys-default keys-modes keys-depth keys-arrows keys-polygon keys-adaptive keys-lights keys-reset keys-panel-back
             keys-shift-arrows keys-normalize keys-fine light-motion mouse-drag mouse-fine mouse-wheel
             mouse-light mouse-light-directional mouse-orbit error-drag hud-words depth-auto
             flat-roundtrip depth-cap compare save quit-q quit-esc resize hud-help help-pages tour-opens plate-pages valgrind)
  add_test(NAME window.${case}
    COMMAND ${SL_TESTS}/window/window_test.sh ${case}
            $<TARGET_FILE:shading-lab> $<TARGET_FILE:shading-render> $<TARGET_FILE:wincmp>
            ${CMAKE_BINARY_DIR}/window-out)
  set_tests_properties(window.${case} PROPERTIES LABELS window TIMEOUT 180)
endforeach()
set_tests_properties(window.valgrind PROPERTIES LABELS "window;valgrind" TIMEOUT 400)
# An exercise solved by keys in the real window: the lab says it is solved.
add_test(NAME window.exercise-solved-by-keys
  COMMAND ${SL_TESTS}/window/exercise_window.sh $<TARGET_FILE:shading-lab>
          ${SL_SRC}/exercises/lecture10.ini)
set_tests_properties(window.exercise-solved-by-keys PROPERTIES LABELS window TIMEOUT 180)
# H shows an exercise's hint once; s saves a state that names its exercise
# and grades (shading-render --check: 1 before solving, 0 after).
add_test(NAME window.exercise-hint-and-save
  COMMAND ${SL_TESTS}/window/exercise_hint_save.sh $<TARGET_FILE:shading-lab>
          $<TARGET_FILE:shading-render> $<TARGET_FILE:wincmp> ${SL_SRC}/exercises/lecture10.ini)
set_tests_properties(window.exercise-hint-and-save PROPERTIES LABELS window TIMEOUT 180)
# scripts/lab.sh builds the lab's two programs, not the test suite.
add_test(NAME scripts.lab-builds-only-the-programs
  COMMAND ${SL_TESTS}/window/lab_script.sh ${SL_SRC})
# A burst of random keys through the real window under Xvfb.
add_test(NAME flood.window
  COMMAND ${SL_TESTS}/flood_window.sh $<TARGET_FILE:shading-lab>
          $<TARGET_FILE:shading-render> $<TARGET_FILE:wincmp> ${CMAKE_BINARY_DIR}/flood-out 200 7)
set_tests_properties(flood.window PROPERTIES LABELS "window;flood" TIMEOUT 300)
# The browser build (label web; off unless SHADING_WEB_TESTS=ON).
include(${SL_TESTS}/web/web_tests.cmake)

# --- Wine: shading-lab.exe (scripts/windows.sh builds it and configures a
# build of its own with these two) against this build's shading-lab, under
# Xvfb, label wine.  Off unless the exe is given.
set(SHADING_WINDOWS_EXE "" CACHE FILEPATH "shading-lab.exe for the Wine tests (scripts/windows.sh)")
set(SHADING_WINE_PREFIX "" CACHE PATH "The Wine prefix the Wine tests run in")
if(SHADING_WINDOWS_EXE)
  add_executable(pngeq wine/pngeq.c)
  target_link_libraries(pngeq PRIVATE shading_core)
  foreach(case pictures keys-trace paths save exit write-fail no-display)
    add_test(NAME wine.${case}
      COMMAND ${SL_TESTS}/wine/wine_test.sh ${case} $<TARGET_FILE:shading-lab>
              ${SHADING_WINDOWS_EXE} $<TARGET_FILE:pngeq> ${SL_SRC})
    # One at a time: the cases share one wineserver (one prefix).
    set_tests_properties(wine.${case} PROPERTIES LABELS wine RUN_SERIAL TRUE TIMEOUT 600
      ENVIRONMENT "WINEPREFIX=${SHADING_WINE_PREFIX};WINEDLLOVERRIDES=mscoree,mshtml,winemenubuilder.exe=d")
  endforeach()
endif()
