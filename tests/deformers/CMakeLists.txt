# The deformers beyond LBS and DQS (issue 14): optimized centers of rotation, delta mush,
# pose-space deformation, the artifact metrics, and the commands that show them.
marionette_add_gtest(deformers_tests
  SOURCES
    cor_test.cpp
    delta_mush_test.cpp
    folded_delta_mush_test.cpp
    psd_test.cpp
    metrics_test.cpp
    artifacts_test.cpp
  LIBS marionette_core)

marionette_add_shell_test(deformers_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/deformers_cli_test.sh)

# The strain color mode (render/strain_colors.hpp), where the renderer is built.
if(MARIONETTE_GUI)
  marionette_add_gtest(deformers_render_tests SOURCES strain_colors_test.cpp LIBS marionette_render)
endif()
