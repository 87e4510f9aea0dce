# Renderer tests. The offscreen ones draw through EGL on Mesa's surfaceless platform, so they
# need no display and run inside `make test` anywhere Mesa's llvmpipe is installed.
if(NOT TARGET marionette_render)
  return()  # built with MARIONETTE_GUI=OFF: no renderer to test
endif()
add_executable(render_tests
  camera_test.cpp
  skeleton_geometry_test.cpp
  weight_colors_test.cpp
  image_test.cpp
  offscreen_render_test.cpp
)
target_link_libraries(render_tests PRIVATE marionette_render GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
if(MARIONETTE_SANITIZE)
  # Mesa's llvmpipe leaves 112 bytes per context behind in code LeakSanitizer cannot name
  # (an unloaded driver module): keep AddressSanitizer's checks, skip its leak report here.
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
endif()

# `marionette render` end to end: runs the real binary.
add_test(NAME render_cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh)
