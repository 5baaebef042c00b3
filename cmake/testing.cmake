# Test helpers.  Each cmocka test function becomes its own ctest test
# "<module>.<function>", so a failure names what broke.  The names are read
# from the test source (every cmocka_unit_test*(name ...) entry), so the
# table in the C file is the only list; the runner refuses a name it does
# not know, so a stale ctest entry fails instead of running nothing.
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

function(sl_add_cmocka_test module source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS;ENV" ${ARGN})
  set(target test_${module})
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE PkgConfig::CMOCKA ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE
    SL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  file(STRINGS ${source} lines REGEX "cmocka_unit_test[a-z_]*\\([A-Za-z0-9_]+")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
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

# Calls <callback>(name expect args) for each case of tests/golden_cases.txt
# (see its header): name is the test's name, expect is empty or
# "--expect-fail;<golden>" for a negative control, args the shading-render
# arguments as a list.  Every place that runs the goldens (the OSMesa
# build, the EGL backend, the llvmpipe determinism runs) reads the table
# through this one parser.
function(sl_foreach_golden_case callback)
  set(file ${CMAKE_SOURCE_DIR}/tests/golden_cases.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} lines)
  foreach(line ${lines})
    if(line MATCHES "^[ \t]*#" OR line MATCHES "^[ \t]*$")
      continue()
    endif()
    string(REGEX MATCH "^([^|]*)\\|(.*)$" _ "${line}")
    string(STRIP "${CMAKE_MATCH_1}" head)
    string(STRIP "${CMAKE_MATCH_2}" args)
    separate_arguments(args UNIX_COMMAND "${args}")
    set(expect)
    if(head MATCHES "^!([^ >]+)[ ]*>[ ]*(.+)$")
      set(name ${CMAKE_MATCH_1})
      set(expect --expect-fail ${CMAKE_MATCH_2})
    else()
      set(name ${head})
    endif()
    cmake_language(CALL ${callback} "${name}" "${expect}" "${args}")
  endforeach()
endfunction()
