# The browser build's tests, included by tests/CMakeLists.txt.
#
# The browser build's PNG writer, natively: a plain unit test, always on.
# Its symbols are png.h's, so libshading_core's png.o is never pulled in.
sl_add_cmocka_test(web_png web/test_web_png.c LIBS shading_core PNG::PNG
  SOURCES sl_fixture.c ${SL_SRC}/src/platform/web_png.c)

# The tests in the browser (label web) are off unless -DSHADING_WEB_TESTS=ON:
# they need Emscripten and headless Chromium (scripts/web.sh installs them)
# and build build-web/ first, which takes minutes; .ci/run decides whether
# to run them.
option(SHADING_WEB_TESTS "Build the browser version and test it in headless Chromium (label web)" OFF)
if(SHADING_WEB_TESTS)
  set(SL_WEB_OUT ${CMAKE_BINARY_DIR}/web)
  # The build itself is the fixture: gl4es with our patches, the lab.
  add_test(NAME web.build COMMAND ${SL_SRC}/scripts/web.sh)
  set_tests_properties(web.build PROPERTIES LABELS web TIMEOUT 900
    FIXTURES_SETUP web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
  # Each patch of patches/gl4es/ has a check that fails without it.
  add_test(NAME web.gl4es_patches COMMAND ${SL_SRC}/scripts/web.sh --check-gl4es)
  set_tests_properties(web.gl4es_patches PROPERTIES LABELS web TIMEOUT 180
    FIXTURES_REQUIRED web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
  # A --keys replay, a tour step and an exercise's verdict: the page's
  # equal the native program's.
  add_test(NAME web.parity
    COMMAND ${SL_TESTS}/web/parity.sh $<TARGET_FILE:shading-render> ${CMAKE_BINARY_DIR}/web-parity)
  set_tests_properties(web.parity PROPERTIES LABELS web TIMEOUT 300
    FIXTURES_REQUIRED web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
  # The pictures of tests/web/cases.txt, page against native, within the
  # bound (RMSE <= 1.5 levels, <= 0.2% of pixels off by more than 2); the
  # cases marked known to differ are reported, not failed.
  add_test(NAME web.pictures
    COMMAND ${SL_TESTS}/web/compare_native.sh ${SL_TESTS}/web/cases.txt
            $<TARGET_FILE:shading-render> ${CMAKE_BINARY_DIR}/web-pictures)
  set_tests_properties(web.pictures PROPERTIES LABELS web TIMEOUT 900
    FIXTURES_REQUIRED web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
  # The error view by its definition, in the page and natively: the heat
  # map of the compared mode's picture against the reference, pixel for
  # pixel (so the page's error view is its own GL's error).
  # The page a student opens (index.html), driven through the DevTools
  # protocol: the URL's state, keys, drag, wheel, resizing, s's downloads,
  # a file chosen or dropped, and the refusals (web/page_test.js).
  add_test(NAME web.page
    COMMAND node --experimental-websocket ${SL_SRC}/web/page_test.js
            $<TARGET_FILE:shading-render> ${CMAKE_BINARY_DIR}/web-page)
  set_tests_properties(web.page PROPERTIES LABELS web TIMEOUT 300
    FIXTURES_REQUIRED web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
  add_test(NAME web.error_view
    COMMAND ${SL_TESTS}/web/heat_check.sh $<TARGET_FILE:shading-render> ${CMAKE_BINARY_DIR}/web-error-view)
  set_tests_properties(web.error_view PROPERTIES LABELS web TIMEOUT 300
    FIXTURES_REQUIRED web_build ENVIRONMENT "WEB_BUILD_DIR=${SL_WEB_OUT}")
endif()
