# The viewer's tests: its rules without a window (app_tests), and the real window under
# Xvfb, driven by real key and mouse events (viewer_window_test.sh).
marionette_add_gtest(app_tests
  SOURCES
    viewer_document_test.cpp
    joint_selection_test.cpp
    key_bindings_test.cpp
    directory_listing_test.cpp
    auto_weights_job_test.cpp
    slider_format_test.cpp
  LIBS marionette_app_model)

# The window itself: needs Xvfb, xdotool and ImageMagick (scripts/install-deps.sh test).
marionette_add_shell_test(viewer_window ${CMAKE_CURRENT_SOURCE_DIR}/viewer_window_test.sh
  ENV RUN_VIEWER=${PROJECT_SOURCE_DIR}/scripts/run-viewer.sh)
# Several windows at once would fight over the CPU and make each one slow, not wrong;
# it still runs alone to keep the rest of `make test` quick.
set_tests_properties(viewer_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
