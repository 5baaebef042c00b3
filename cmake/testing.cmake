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
