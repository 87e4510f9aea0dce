# Renderer tests. The offscreen ones draw through EGL on Mesa's surfaceless platform, so they
# need no display and run inside `make test` anywhere Mesa's llvmpipe is installed.
set(render_env "")
if(MARIONETTE_SANITIZE)
  # Mesa's llvmpipe leaves 112 bytes per context behind in code LeakSanitizer cannot name
  # (an unloaded driver module): keep AddressSanitizer's checks, skip its leak report here.
  set(render_env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
marionette_add_gtest(render_tests
  SOURCES
    camera_test.cpp
    skeleton_geometry_test.cpp
    weight_colors_test.cpp
    joint_palette_test.cpp
    image_test.cpp
    offscreen_render_test.cpp
    texture_render_test.cpp
  LIBS marionette_render
  ENVIRONMENT ${render_env})

# `marionette render` end to end: runs the real binary.
marionette_add_shell_test(render_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh)
