# Renderer tests. The offscreen ones draw through EGL on Mesa's surfaceless platform, so they
# need no display and run inside `make test` anywhere Mesa's llvmpipe is installed.
# Under the sanitizers these run with LeakSanitizer on, like every test: `make test-asan`
# preloads Mesa's driver, so its frames keep their names, and tests/sanitizers/lsan.supp would
# name any leak of Mesa's own (it has needed none so far).
marionette_add_gtest(render_tests
  SOURCES
    camera_test.cpp
    skeleton_geometry_test.cpp
    weight_colors_test.cpp
    joint_palette_test.cpp
    image_test.cpp
    offscreen_render_test.cpp
    texture_render_test.cpp
  LIBS marionette_render)

# `marionette render` end to end: runs the real binary.
marionette_add_shell_test(render_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.sh)
