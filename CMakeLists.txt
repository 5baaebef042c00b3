cmake_minimum_required(VERSION 3.18)
project(shading_lab VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHADING_WERROR "Treat warnings as errors" ON)
option(SHADING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADING_BUILD_TESTS "Build the tests" ON)
option(SHADING_FUZZ "Build the libFuzzer targets (clang only; see scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHADING_WERROR)
  add_compile_options(-Werror)
endif()
if(SHADING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# POSIX for mkstemp, rename, clock_gettime, strtok_r.
add_compile_definitions(_POSIX_C_SOURCE=200809L SHADING_VERSION="${PROJECT_VERSION}")

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED)            # headers (and libGL for the window front end)
find_package(GLUT REQUIRED)
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
find_library(MATH_LIBRARY m)
# Headless backend (include/shading/headless.h): OSMesa, or EGL's
# surfaceless platform where OSMesa is gone (Mesa >= 25.1).  Empty picks
# osmesa when it is installed, else egl.  See docs/reliability.md.
set(SHADING_HEADLESS "" CACHE STRING "Headless GL backend: osmesa or egl (empty: osmesa if found, else egl)")
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl opengl)
if(NOT SHADING_HEADLESS)
  set(SHADING_HEADLESS egl)
  if(OSMESA_FOUND)
    set(SHADING_HEADLESS osmesa)
  endif()
endif()
if(NOT SHADING_HEADLESS MATCHES "^(osmesa|egl)$")
  message(FATAL_ERROR "SHADING_HEADLESS='${SHADING_HEADLESS}': expected osmesa or egl")
elseif(SHADING_HEADLESS STREQUAL "osmesa" AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "SHADING_HEADLESS=osmesa but osmesa.pc is missing: install libosmesa6-dev or use -DSHADING_HEADLESS=egl")
elseif(SHADING_HEADLESS STREQUAL "egl" AND NOT EGL_FOUND)
  message(FATAL_ERROR "SHADING_HEADLESS=egl but egl.pc/opengl.pc are missing: install libegl-dev and libegl-mesa0")
endif()
message(STATUS "shading-render headless backend: ${SHADING_HEADLESS}")

# The layers, bottom up (README "Layout"; tests/check_layers.sh enforces
# that no file includes a header of a layer above its own):
#   src/core      no GL and no window system
#   src/gl        GL calls only; linked against no GL library of its own:
#                 each front end brings its GL (libOSMesa or libGL), see
#                 DESIGN.md on why the two never meet in one process
#   src/platform  where a GL context comes from: OSMesa, EGL, freeglut
#   src/app       the mains

# --- core ---
# The C export's program is a real C file (its test compiles it as it
# is); the build turns it into an array of lines for export_c.c, in the
# build directory, with CMake alone.
set(SL_EXPORT_TEMPLATE src/core/export/lab_program.c)
set(SL_EXPORT_TEMPLATE_C ${CMAKE_BINARY_DIR}/generated/export_template.c)
add_custom_command(OUTPUT ${SL_EXPORT_TEMPLATE_C}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${SL_EXPORT_TEMPLATE} -DOUTPUT=${SL_EXPORT_TEMPLATE_C}
          -DNAME=sl_export_template -P ${CMAKE_SOURCE_DIR}/cmake/embed_lines.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/${SL_EXPORT_TEMPLATE} ${CMAKE_SOURCE_DIR}/cmake/embed_lines.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Embedding ${SL_EXPORT_TEMPLATE}"
  VERBATIM)
add_library(shading_core STATIC
  src/core/vec.c
  src/core/mesh.c
  src/core/mesh_cache.c
  src/core/mesh_variants.c
  src/core/scene.c
  src/core/scene_file.c
  src/core/ini_lines.c
  src/core/materials.c
  src/core/state.c
  src/core/lab.c
  src/core/lab_lights.c
  src/core/lab_lessons.c
  src/core/lab_mesh_keys.c
  src/core/keys.c
  src/core/tour.c
  src/core/tour_file.c
  src/core/exercise.c
  src/core/exercise_file.c
  src/core/exercise_layout.c
  src/core/image.c
  src/core/png.c
  src/core/golden.c
  src/core/file_write.c
  src/core/cli.c
  src/core/draw_path.c
  src/core/frame.c
  src/core/camera.c
  src/core/mode.c
  src/core/compare_cells.c
  src/core/reference.c
  src/core/depth_auto.c
  src/core/mesh_adaptive.c
  src/core/adaptive_picks.c
  src/core/decimal.c
  src/core/glcalls.c
  src/core/textbox.c
  src/core/hud.c
  src/core/help_layout.c
  src/core/keepout.c
  src/core/layout.c
  src/core/lab_view.c
  src/core/mouse.c
  src/core/shot.c
  src/core/state_file.c
  src/core/panel.c
  src/core/plate.c
  src/core/export_c.c
  ${SL_EXPORT_TEMPLATE_C}
)
target_include_directories(shading_core PUBLIC include)
target_link_libraries(shading_core PUBLIC PkgConfig::CGLM PkgConfig::INIH PNG::PNG ${MATH_LIBRARY})

# --- gl ---
add_library(shading_gl STATIC
  src/gl/render.c
  src/gl/gl_mesh.c
  src/gl/mesh_draw.c
  src/gl/gizmo.c
  src/gl/readback.c
  src/gl/view_cache.c
  src/gl/pixel_views.c
  src/gl/lab_frame.c
  src/gl/compare.c
  src/gl/text.c
  src/gl/glcalls_draw.c
  src/gl/panel_draw.c
  src/gl/plate_draw.c
  src/gl/exercise_view.c
)
target_include_directories(shading_gl PUBLIC include ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_gl PUBLIC shading_core)

# --- platform: the headless context, OSMesa or EGL behind headless.h ---
function(sl_add_headless target backend)
  add_library(${target} STATIC src/platform/headless_${backend}.c)
  target_include_directories(${target} PUBLIC include)
  if(backend STREQUAL "osmesa")
    target_link_libraries(${target} PUBLIC shading_gl PkgConfig::OSMESA)
  else()
    target_link_libraries(${target} PUBLIC shading_gl PkgConfig::EGL)
  endif()
endfunction()
sl_add_headless(shading_headless ${SHADING_HEADLESS})

# --- app ---
add_executable(shading-render src/app/main_render.c)
target_link_libraries(shading-render PRIVATE shading_headless)
# shading-lab links freeglut and libGL, never OSMesa (DESIGN.md).
# --- platform: the window, freeglut + libGL ---
add_library(shading_glut STATIC src/platform/glut_shell.c)
target_include_directories(shading_glut PUBLIC include)
target_link_libraries(shading_glut PUBLIC shading_gl GLUT::GLUT OpenGL::GL)
add_executable(shading-lab src/app/main_lab.c src/app/lab_window.c)
target_link_libraries(shading-lab PRIVATE shading_glut)

# The EGL backend beside OSMesa: shading-render-egl is the same
# main_render.c linked with headless_egl.c, libEGL and glvnd's libOpenGL
# (never with libOSMesa: DESIGN.md); the golden cases run through it too.
# When EGL is the primary backend, shading-render is that build already.
set(SL_EGL_RENDER "")
if(EGL_FOUND AND NOT SHADING_HEADLESS STREQUAL "egl")
  sl_add_headless(shading_headless_egl egl)
  add_executable(shading-render-egl src/app/main_render.c)
  target_link_libraries(shading-render-egl PRIVATE shading_headless_egl)
  set(SL_EGL_RENDER shading-render-egl)
elseif(SHADING_HEADLESS STREQUAL "egl")
  set(SL_EGL_RENDER shading-render)
endif()

# --- bench: speed against error.  Run by scripts/bench.sh, not by ctest
# (speed is shown by figures, never by timed tests). ---
add_library(shading_bench_util STATIC bench/bench_util.c)
target_include_directories(shading_bench_util PUBLIC bench ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_bench_util PUBLIC shading_headless)
add_executable(shading-bench
  bench/bench_main.c
  bench/bench_draw.c
  bench/bench_grid.c
  bench/bench_paths.c
  bench/bench_targets.c
  bench/bench_report.c
  bench/bench_plot.c
  bench/bench_measure.c)
target_link_libraries(shading-bench PRIVATE shading_bench_util)

# --- libFuzzer targets: only in a clang build made by scripts/fuzz.sh,
# which puts -fsanitize=fuzzer-no-link,address,undefined into CMAKE_C_FLAGS
# so the core itself carries coverage counters. ---
set(SL_FUZZ_TARGETS keys cli png scene tour exercise)
if(SHADING_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADING_FUZZ needs clang (libFuzzer): configure with CC=clang")
  endif()
  foreach(t ${SL_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz/fuzz_${t}.c)
    target_link_libraries(fuzz_${t} PRIVATE shading_core)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()

if(SHADING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
