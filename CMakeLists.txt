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
pkg_check_modules(CGLM REQUIRED IMPORTED_TARGET cglm)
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
find_library(MATH_LIBRARY m)

# --- the core: no window system and no GL calls (mesh, scene, lab, image) ---
add_library(shading_core STATIC
  src/vec.c
  src/mesh.c
  src/mesh_cache.c
  src/scene.c
  src/lab.c
  src/keys.c
  src/image.c
  src/cli.c
  src/draw_path.c
)
target_include_directories(shading_core PUBLIC include)
target_link_libraries(shading_core PUBLIC PkgConfig::CGLM PNG::PNG ${MATH_LIBRARY})

# --- the renderer: the only code that issues GL calls for the scene.  It is
# linked against no GL library of its own: each front end brings its GL
# (libOSMesa or libGL), see DESIGN.md on why the two never meet. ---
add_library(shading_render STATIC src/render.c)
target_include_directories(shading_render PUBLIC include ${OPENGL_INCLUDE_DIR})
target_link_libraries(shading_render PUBLIC shading_core)

# --- headless context: OSMesa or EGL behind one small interface ---
if(SHADING_HEADLESS STREQUAL "osmesa")
  add_library(shading_headless STATIC src/headless_osmesa.c)
  target_link_libraries(shading_headless PUBLIC PkgConfig::OSMESA)
else()
  add_library(shading_headless STATIC src/headless_egl.c)
  target_link_libraries(shading_headless PUBLIC PkgConfig::EGL)
endif()
target_include_directories(shading_headless PUBLIC include)
# The backends read back through render.c's sl_read_rgb.
target_link_libraries(shading_headless PUBLIC shading_render)

add_executable(shading-render src/main_render.c)
target_link_libraries(shading-render PRIVATE shading_render shading_headless)

# Areas added by later issues keep their build rules in cmake/*.cmake so
# that each can grow without touching the others.
file(GLOB SHADING_AREA_FILES ${CMAKE_CURRENT_SOURCE_DIR}/cmake/area-*.cmake)
list(SORT SHADING_AREA_FILES)

if(SHADING_BUILD_TESTS)
  enable_testing()
  include(cmake/testing.cmake)
  add_subdirectory(tests)
endif()

foreach(area ${SHADING_AREA_FILES})
  include(${area})
endforeach()
