# The viewer's tests: its rules without a window (app_tests: the document, the history, the
# selection, the projections), the tools without a window (viewer_tools_tests: keys, panes,
# edits through the tool interface), and the real window under Xvfb, driven by real key
# and mouse events (viewer_window_test.sh, on the helpers of window_lib.sh).
marionette_add_gtest(app_tests
  SOURCES
    document_test.cpp
    history_test.cpp
    selection_test.cpp
    pane_view_test.cpp
    status_line_test.cpp
    directory_listing_test.cpp
    auto_weights_job_test.cpp
    slider_format_test.cpp
  LIBS marionette_app_model)

marionette_add_gtest(viewer_tools_tests
  SOURCES tools_test.cpp
  LIBS marionette_app)

# The window itself: needs Xvfb, xdotool and ImageMagick (scripts/install-deps.sh test).
# Other window tests source window_lib.sh the same way (see the top of that file).
marionette_add_shell_test(viewer_window ${CMAKE_CURRENT_SOURCE_DIR}/viewer_window_test.sh
  ENV RUN_VIEWER=${PROJECT_SOURCE_DIR}/scripts/run-viewer.sh)
# Several windows at once would fight over the CPU and make each one slow, not wrong;
# it still runs alone to keep the rest of `make test` quick.
set_tests_properties(viewer_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
