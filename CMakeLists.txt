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
if(WIN32)
  # mingw's own printf family (C99 %zu and %g, as glibc prints them),
  # not msvcrt's: the traces and file texts must read the same on both.
  add_compile_definitions(__USE_MINGW_ANSI_STDIO=1)
  # One shading-lab.exe for a student, with no DLL beside it but the
  # system's: static libraries only (zlib's import library is found first
  # otherwise), static libgcc.
  option(SHADING_STATIC "Link shading-lab.exe statically" ON)
  if(SHADING_STATIC)
    set(CMAKE_FIND_LIBRARY_SUFFIXES .a)
    add_link_options(-static -static-libgcc)
  endif()
endif()

if(APPLE)
  # Apple's GL and GLUT still work; they are deprecated since macOS 10.14.
  add_compile_definitions(GL_SILENCE_DEPRECATION)
endif()

find_package(PkgConfig REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED)            # headers (and libGL for the window front end)
# freeglut's own CMake config first where FindGLUT cannot see it (on
# Windows it installs no GL/glut.h), FindGLUT elsewhere.
if(WIN32)
  find_package(FreeGLUT CONFIG REQUIRED)
  if(SHADING_STATIC AND TARGET FreeGLUT::freeglut_static)
    set(SL_GLUT_TARGET FreeGLUT::freeglut_static)
  else()
    set(SL_GLUT_TARGET FreeGLUT::freeglut)
  endif()
else()
  find_package(GLUT REQUIRED)
  set(SL_GLUT_TARGET GLUT::GLUT)
endif()
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
find_library(MATH_LIBRARY m)
# Headless backend (src/platform/headless.h): OSMesa, or EGL's
# surfaceless platform where OSMesa is gone (Mesa >= 25.1).  Empty picks
# osmesa when it is installed, else egl, else none: then only the window
# program and its libraries are built, and configure says what it left out.
# See docs/reliability.md.
set(SHADING_HEADLESS "" CACHE STRING "Headless GL backend: osmesa, egl or none (empty: the first found)")
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl opengl)
if(NOT SHADING_HEADLESS)
  set(SHADING_HEADLESS none)
  if(OSMESA_FOUND)
    set(SHADING_HEADLESS osmesa)
  elseif(EGL_FOUND)
    set(SHADING_HEADLESS egl)
  endif()
endif()
if(NOT SHADING_HEADLESS MATCHES "^(osmesa|egl|none)$")
  message(FATAL_ERROR "SHADING_HEADLESS='${SHADING_HEADLESS}': expected osmesa, egl or none")
elseif(SHADING_HEADLESS STREQUAL "osmesa" AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "SHADING_HEADLESS=osmesa but osmesa.pc is missing: install libosmesa6-dev or use -DSHADING_HEADLESS=egl")
elseif(SHADING_HEADLESS STREQUAL "egl" AND NOT EGL_FOUND)
  message(FATAL_ERROR "SHADING_HEADLESS=egl but egl.pc/opengl.pc are missing: install libegl-dev and libegl-mesa0")
endif()
if(SHADING_HEADLESS STREQUAL "none")
  set(SL_HEADLESS_FOUND OFF)
  message(WARNING "No headless GL (neither osmesa.pc nor egl.pc): building shading-lab and its "
                  "libraries only; left out: shading-render, shading-render-egl, shading-bench "
                  "and the tests that need them (install libosmesa6-dev or libegl-dev for those)")
else()
  set(SL_HEADLESS_FOUND ON)
  message(STATUS "shading-render headless backend: ${SHADING_HEADLESS}")
endif()

# The layers, bottom up (docs/design.md "Shape"; tests/check_layers.sh
# checks what the compiler cannot, such as rings of modules):
#   src/os        the operating system's calls (files, threads, clock,
#                 paths): a header each, a POSIX and a Win32 backend
#   src/core      no GL and no window system, a folder per concern
#   src/gl        GL calls only; linked against no GL library of its own:
#                 each front end brings its GL (libOSMesa or libGL), see
#                 docs/design.md on why the two never meet in one process
#   src/platform  where a GL context comes from: OSMesa, EGL, freeglut
#   src/app       the mains
# An include names its folder ("core/geom/mesh.h").  Each layer compiles
# against an include root of its own that holds only itself and the layers
# below it (links made here, in the build directory), so a core file that
# includes "gl/render.h" fails to build instead of passing a review.
set(SL_LAYERS os core gl platform app)
set(_below "")
foreach(layer ${SL_LAYERS})
  list(APPEND _below ${layer})
  set(SL_INCLUDE_${layer} ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${SL_INCLUDE_${layer}})
  foreach(dir ${_below})
    if(NOT EXISTS ${SL_INCLUDE_${layer}}/${dir})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${dir} ${SL_INCLUDE_${layer}}/${dir} SYMBOLIC)
    endif()
  endforeach()
endforeach()
# A layer's sources are the .c files of its folders: a new module is a
# new file, with nothing to list twice.
# An os header's backends are NAME_posix.c and NAME_win32.c: the build
# takes the one of the system it builds for.
function(sl_layer_sources out layer)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.c)
  list(FILTER files EXCLUDE REGEX "/codegen/export/")
  if(WIN32)
    list(FILTER files EXCLUDE REGEX "_posix\\.c$")
  else()
    list(FILTER files EXCLUDE REGEX "_win32\\.c$")
  endif()
  set(${out} ${files} PARENT_SCOPE)
endfunction()

# --- os ---
sl_layer_sources(SL_OS_SOURCES os)
add_library(shading_os STATIC ${SL_OS_SOURCES})
target_include_directories(shading_os PUBLIC ${SL_INCLUDE_os})

# --- core ---
# The C export's program is a real C file (its test compiles it as it
# is); the build turns it into an array of lines for export_c.c, in the
# build directory, with CMake alone.
set(SL_EXPORT_TEMPLATE src/core/codegen/export/lab_program.c)
set(SL_EXPORT_TEMPLATE_C ${CMAKE_BINARY_DIR}/generated/export_template.c)
add_custom_command(OUTPUT ${SL_EXPORT_TEMPLATE_C}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${SL_EXPORT_TEMPLATE} -DOUTPUT=${SL_EXPORT_TEMPLATE_C}
          -DNAME=sl_export_template -P ${CMAKE_SOURCE_DIR}/cmake/embed_lines.cmake
  DEPENDS ${CMAKE_SOURCE_DIR}/${SL_EXPORT_TEMPLATE} ${CMAKE_SOURCE_DIR}/cmake/embed_lines.cmake
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Embedding ${SL_EXPORT_TEMPLATE}"
  VERBATIM)
# The two typefaces (core/ui/font.h) are embedded the same way, as byte
# arrays (cmake/embed_binary.cmake), so no font file is needed at run time
# and the Windows zip holds none; stb_truetype (header-only) measures and
# rasterizes them.  Debian: fonts-dejavu-core, libstb-dev.
set(SL_FONT_DIR /usr/share/fonts/truetype/dejavu CACHE PATH "Where DejaVuSans.ttf and DejaVuSansMono.ttf are")
find_path(STB_TRUETYPE_DIR stb_truetype.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH)
if(NOT STB_TRUETYPE_DIR)
  message(FATAL_ERROR "stb_truetype.h is missing: install libstb-dev")
endif()
set(SL_FONT_C "")
foreach(font sans:DejaVuSans.ttf mono:DejaVuSansMono.ttf)
  string(REPLACE ":" ";" pair ${font})
  list(GET pair 0 face)
  list(GET pair 1 file)
  set(out ${CMAKE_BINARY_DIR}/generated/font_${face}.c)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${SL_FONT_DIR}/${file} -DOUTPUT=${out}
            -DNAME=sl_font_${face} -P ${CMAKE_SOURCE_DIR}/cmake/embed_binary.cmake
    DEPENDS ${SL_FONT_DIR}/${file} ${CMAKE_SOURCE_DIR}/cmake/embed_binary.cmake
    COMMENT "Embedding ${file}"
    VERBATIM)
  list(APPEND SL_FONT_C ${out})
endforeach()
sl_layer_sources(SL_CORE_SOURCES core)
add_library(shading_core STATIC ${SL_CORE_SOURCES} ${SL_EXPORT_TEMPLATE_C} ${SL_FONT_C})
# The reference's rows are loops over columns that GCC makes SIMD
# (reference.c): sqrt vectorizes only when it need not set errno, and a
# select of two computed values only when no trap is assumed; the lab
# reads neither errno nor the floating-point flags, and the values are
# IEEE's either way (the same bits: reference_fast's test).
set_source_files_properties(src/core/light/reference.c PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-trapping-math;-ftree-vectorize")
target_include_directories(shading_core PUBLIC ${SL_INCLUDE_core})
target_include_directories(shading_core SYSTEM PRIVATE ${STB_TRUETYPE_DIR})
target_link_libraries(shading_core PUBLIC shading_os PkgConfig::CGLM PkgConfig::INIH PNG::PNG ${MATH_LIBRARY})

# --- gl ---
sl_layer_sources(SL_GL_SOURCES gl)
add_library(shading_gl STATIC ${SL_GL_SOURCES})
target_include_directories(shading_gl PUBLIC ${SL_INCLUDE_gl} ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_gl PUBLIC shading_core)

# --- platform: the headless context, OSMesa or EGL behind headless.h,
# with the steps the backends share (headless_common.c) ---
function(sl_add_headless target backend)
  add_library(${target} STATIC src/platform/headless_${backend}.c src/platform/headless_common.c)
  target_include_directories(${target} PUBLIC ${SL_INCLUDE_platform})
  if(backend STREQUAL "osmesa")
    target_link_libraries(${target} PUBLIC shading_gl PkgConfig::OSMESA)
  else()
    target_link_libraries(${target} PUBLIC shading_gl PkgConfig::EGL)
  endif()
endfunction()
if(SL_HEADLESS_FOUND)
  sl_add_headless(shading_headless ${SHADING_HEADLESS})
endif()

# --- app ---
if(SL_HEADLESS_FOUND)
  add_executable(shading-render src/app/main_render.c)
  target_include_directories(shading-render PRIVATE ${SL_INCLUDE_app})
  target_link_libraries(shading-render PRIVATE shading_headless)
endif()
# shading-lab links freeglut and libGL, never OSMesa (docs/design.md).
# --- platform: the window, freeglut + libGL ---
add_library(shading_glut STATIC src/platform/glut_shell.c)
target_include_directories(shading_glut PUBLIC ${SL_INCLUDE_platform})
target_link_libraries(shading_glut PUBLIC shading_gl ${SL_GLUT_TARGET} OpenGL::GL)
# The shell against classic GLUT (Apple's framework): compiled in every
# build with freeglut's extensions hidden (its plain GL/glut.h), so a
# freeglut-only call that is not guarded fails here, not on a Mac.
if(NOT WIN32)
  add_library(shading_glut_classic OBJECT src/platform/glut_shell.c)
  target_include_directories(shading_glut_classic PRIVATE ${SL_INCLUDE_platform})
  target_compile_definitions(shading_glut_classic PRIVATE SL_CLASSIC_GLUT)
  target_link_libraries(shading_glut_classic PRIVATE shading_gl)
endif()
add_executable(shading-lab src/app/main_lab.c src/app/lab_window.c)
target_include_directories(shading-lab PRIVATE ${SL_INCLUDE_app})
target_link_libraries(shading-lab PRIVATE shading_glut)

# The EGL backend beside OSMesa: shading-render-egl is the same
# main_render.c linked with headless_egl.c, libEGL and glvnd's libOpenGL
# (never with libOSMesa: docs/design.md); the golden cases run through it too.
# When EGL is the primary backend, shading-render is that build already.
set(SL_EGL_RENDER "")
if(EGL_FOUND AND SHADING_HEADLESS STREQUAL "osmesa")
  sl_add_headless(shading_headless_egl egl)
  add_executable(shading-render-egl src/app/main_render.c)
  target_include_directories(shading-render-egl PRIVATE ${SL_INCLUDE_app})
  target_link_libraries(shading-render-egl PRIVATE shading_headless_egl)
  set(SL_EGL_RENDER shading-render-egl)
elseif(SHADING_HEADLESS STREQUAL "egl")
  set(SL_EGL_RENDER shading-render)
endif()

# --- bench: speed against error.  Run by scripts/bench.sh, not by ctest
# (speed is shown by figures, never by timed tests). ---
if(SL_HEADLESS_FOUND)
add_library(shading_bench_util STATIC bench/bench_util.c)
target_include_directories(shading_bench_util PUBLIC bench ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_bench_util PUBLIC shading_headless)
add_executable(shading-bench
  bench/bench_main.c
  bench/bench_draw.c
  bench/bench_grid.c
  bench/bench_paths.c
  bench/bench_targets.c
  bench/bench_pixel.c
  bench/bench_report.c
  bench/bench_plot.c
  bench/bench_measure.c)
target_link_libraries(shading-bench PRIVATE shading_bench_util)
endif()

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

if(SHADING_BUILD_TESTS AND NOT SL_HEADLESS_FOUND)
  message(WARNING "Tests left out: most of them draw through shading-render's headless GL")
elseif(SHADING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
