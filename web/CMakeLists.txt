# The browser build (scripts/web.sh configures it with emcmake): the lab's
# core and gl layers, unchanged, linked against gl4es's libGL.a (GL 1.x on
# WebGL), with the browser's platform files in place of OSMesa and
# freeglut.  The two programs are the native ones, main_render.c and
# main_lab.c as they are: shading-render.js runs one command line per page
# load (scripts/web.sh --render), shading-lab.js is the lab in the page.
cmake_minimum_required(VERSION 3.18)
project(shading_lab_web VERSION 0.1.0 LANGUAGES C)
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "web/: configure with emcmake (scripts/web.sh does)")
endif()
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

set(GL4ES_DIR "" CACHE PATH "gl4es source tree, built (include/, lib/libGL.a)")
set(INIH_DIR "" CACHE PATH "inih r55 source (ini.c, ini.h)")
set(CGLM_INCLUDE /usr/include CACHE PATH "the folder holding cglm/ (header-only use)")
if(NOT EXISTS ${GL4ES_DIR}/lib/libGL.a OR NOT EXISTS ${INIH_DIR}/ini.c)
  message(FATAL_ERROR "GL4ES_DIR='${GL4ES_DIR}' and INIH_DIR='${INIH_DIR}': expected a built gl4es and inih r55 (scripts/web.sh sets them)")
endif()
get_filename_component(SL_TOP ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

# The native warnings; clang (Emscripten's compiler) also counts a
# positional initializer that leaves trailing fields zero, which gcc's
# -Wextra and the lab's tables take as C11 defines it.
add_compile_options(-Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)
add_compile_definitions(_POSIX_C_SOURCE=200809L SHADING_VERSION="${PROJECT_VERSION}")
# WebGL reads no depth buffer back: the per-pixel views take a frame's
# coverage from a colour mask instead (pixel_views.c).
add_compile_definitions(SL_COVERAGE_FROM_MASK)
# WebGL has no flat interpolation: a flat fan is drawn as triangles that
# carry their provoking vertex's colour (calls_run.c).
add_compile_definitions(SL_FLAT_BY_PROVOKING_VERTEX)
# The help's line on what the page does differently (lab.c).
add_compile_definitions(SL_HELP_BROWSER_NOTE)

# cglm alone, not the host's /usr/include (its libc headers would shadow
# Emscripten's).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/include)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/include/cglm)
  file(CREATE_LINK ${CGLM_INCLUDE}/cglm ${CMAKE_BINARY_DIR}/include/cglm SYMBOLIC)
endif()

# The export's template, embedded as in the native build (CMakeLists.txt).
set(SL_EXPORT_TEMPLATE_C ${CMAKE_BINARY_DIR}/generated/export_template.c)
add_custom_command(OUTPUT ${SL_EXPORT_TEMPLATE_C}
  COMMAND ${CMAKE_COMMAND} -DINPUT=src/core/codegen/export/lab_program.c -DOUTPUT=${SL_EXPORT_TEMPLATE_C}
          -DNAME=sl_export_template -P ${SL_TOP}/cmake/embed_lines.cmake
  DEPENDS ${SL_TOP}/src/core/codegen/export/lab_program.c ${SL_TOP}/cmake/embed_lines.cmake
  WORKING_DIRECTORY ${SL_TOP}
  VERBATIM)

# The two typefaces, embedded as the native build embeds them
# (CMakeLists.txt, core/ui/font.h); stb_truetype from its own folder.
set(SL_FONT_DIR /usr/share/fonts/truetype/dejavu CACHE PATH "Where DejaVuSans.ttf and DejaVuSansMono.ttf are")
set(STB_INCLUDE /usr/include/stb CACHE PATH "the folder holding stb_truetype.h")
if(NOT EXISTS ${CMAKE_BINARY_DIR}/stb)
  file(CREATE_LINK ${STB_INCLUDE} ${CMAKE_BINARY_DIR}/stb SYMBOLIC)
endif()
set(SL_FONT_C "")
foreach(face sans mono)
  set(file DejaVuSans.ttf)
  if(face STREQUAL "mono")
    set(file DejaVuSansMono.ttf)
  endif()
  set(out ${CMAKE_BINARY_DIR}/generated/font_${face}.c)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${SL_FONT_DIR}/${file} -DOUTPUT=${out}
            -DNAME=sl_font_${face} -P ${SL_TOP}/cmake/embed_binary.cmake
    DEPENDS ${SL_FONT_DIR}/${file} ${SL_TOP}/cmake/embed_binary.cmake
    VERBATIM)
  list(APPEND SL_FONT_C ${out})
endforeach()

# The layers' .c files, as the native build globs them (os, core, gl); png.c needs libpng
# and zlib, which the browser build has not: web_png.c stands in.
file(GLOB_RECURSE SL_CORE CONFIGURE_DEPENDS ${SL_TOP}/src/core/*.c)
list(FILTER SL_CORE EXCLUDE REGEX "/codegen/export/|/core/image/png\\.c$")
file(GLOB_RECURSE SL_GL CONFIGURE_DEPENDS ${SL_TOP}/src/gl/*.c)
# The operating system's calls: Emscripten's libc is POSIX's (its files in
# the page's in-memory file system; without -pthread no thread starts, and
# sys_posix.c then runs the jobs in turn).
file(GLOB SL_OS CONFIGURE_DEPENDS ${SL_TOP}/src/os/*.c)
list(FILTER SL_OS EXCLUDE REGEX "_win32\\.c$")
add_library(sl_web STATIC ${SL_OS} ${SL_CORE} ${SL_GL} ${SL_EXPORT_TEMPLATE_C} ${SL_FONT_C}
  ${SL_TOP}/src/platform/web_gl.c ${SL_TOP}/src/platform/web_png.c)
target_include_directories(sl_web PUBLIC ${SL_TOP}/src ${GL4ES_DIR}/include ${INIH_DIR})
target_include_directories(sl_web SYSTEM PUBLIC ${CMAKE_BINARY_DIR}/include ${CMAKE_BINARY_DIR}/stb)
add_library(sl_inih STATIC ${INIH_DIR}/ini.c)
target_include_directories(sl_inih PUBLIC ${INIH_DIR})
target_compile_options(sl_inih PRIVATE -w)
target_link_libraries(sl_web PUBLIC sl_inih ${GL4ES_DIR}/lib/libGL.a)

# The page gives the files (scenes, tours, exercises, and those a command
# line names) to the program's in-memory file system; the program runs
# when the page calls it (callMain), once per load.
# FULL_ES2: gl4es draws from client-side arrays, as GLES2 allows and WebGL
# does not; Emscripten then copies them into buffers for each draw.
set(SL_WEB_LINK
  -sMIN_WEBGL_VERSION=1 -sMAX_WEBGL_VERSION=1 -sFULL_ES2=1
  -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sINVOKE_RUN=0 -sEXIT_RUNTIME=1
  -sEXPORTED_RUNTIME_METHODS=callMain,FS -sENVIRONMENT=web
  )

add_executable(shading-render ${SL_TOP}/src/app/main_render.c ${SL_TOP}/src/platform/web_headless.c
  ${SL_TOP}/src/platform/headless_common.c)
target_link_libraries(shading-render PRIVATE sl_web)
target_link_options(shading-render PRIVATE ${SL_WEB_LINK} -sEXPORT_NAME=SlProgram)

add_executable(shading-lab ${SL_TOP}/src/app/main_lab.c ${SL_TOP}/src/app/lab_window.c
  ${SL_TOP}/src/platform/web_shell.c)
target_link_libraries(shading-lab PRIVATE sl_web)
target_link_options(shading-lab PRIVATE ${SL_WEB_LINK} -sEXPORT_NAME=SlProgram)

# The check of the gl4es patches (tests/web/gl4es_check.c), run in the
# browser by scripts/web.sh --check-gl4es.
add_executable(gl4es-check ${SL_TOP}/tests/web/gl4es_check.c)
target_link_libraries(gl4es-check PRIVATE sl_web)
target_link_options(gl4es-check PRIVATE ${SL_WEB_LINK} -sEXPORT_NAME=SlProgram)
