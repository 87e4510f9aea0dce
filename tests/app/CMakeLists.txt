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
    clip_commands_test.cpp
    rotate_gizmo_test.cpp
    sculpt_brush_test.cpp
  LIBS marionette_app_model)

marionette_add_gtest(viewer_tools_tests
  SOURCES tools_test.cpp
  LIBS marionette_app)
# The Pose tool (picking, rotate gizmo, IK drags) through the same interface.
marionette_add_gtest(pose_tool_tests SOURCES pose_tool_test.cpp LIBS marionette_app)

# The window itself: needs Xvfb, xdotool and ImageMagick (scripts/install-deps.sh test).
# Other window tests source window_lib.sh the same way (see the top of that file).
marionette_add_shell_test(viewer_window ${CMAKE_CURRENT_SOURCE_DIR}/viewer_window_test.sh
  ENV RUN_VIEWER=${PROJECT_SOURCE_DIR}/scripts/run-viewer.sh)
# Several windows at once would fight over the CPU and make each one slow, not wrong;
# it still runs alone to keep the rest of `make test` quick.
set_tests_properties(viewer_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 LABELS window)

# The panel and state as a new user meets them (Esc, messages, sizes, replacing files, a
# 200,000-joint chain).
marionette_add_shell_test(viewer_panel ${CMAKE_CURRENT_SOURCE_DIR}/viewer_panel_test.sh)
set_tests_properties(viewer_panel PROPERTIES RUN_SERIAL TRUE TIMEOUT 900 LABELS window)

# The timeline in the window (keys, playback, curves, keyframe files), on the same helpers.
marionette_add_shell_test(timeline_window ${CMAKE_CURRENT_SOURCE_DIR}/timeline_window_test.sh
  ENV ANIM_DATA=${PROJECT_SOURCE_DIR}/tests/anim/data)
set_tests_properties(timeline_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)
# The mesh IK tool in the real window (tests/meshik has its other tests).
marionette_add_shell_test(meshik_window ${CMAKE_CURRENT_SOURCE_DIR}/meshik_window_test.sh)
set_tests_properties(meshik_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)

# The Pose tool's window test: picking, an IK drag of the hand, Ctrl+Z, a pinned foot.
marionette_add_shell_test(ik_window ${CMAKE_CURRENT_SOURCE_DIR}/ik_window_test.sh)
set_tests_properties(ik_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)

# The Scene tool (outliner, light, shadows, reflection, scene files) in the real window.
marionette_add_shell_test(scene_window ${CMAKE_CURRENT_SOURCE_DIR}/scene_window_test.sh)
set_tests_properties(scene_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)
# The joint list and sliders on the second instance of a scene, selected in the outliner.
marionette_add_shell_test(scene_sliders_window ${CMAKE_CURRENT_SOURCE_DIR}/scene_sliders_window_test.sh)
set_tests_properties(scene_sliders_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)
# The Sculpt tool (strokes, add as corrective, undo, save) and `view --psd` in the real window.
marionette_add_shell_test(sculpt_window ${CMAKE_CURRENT_SOURCE_DIR}/sculpt_window_test.sh)
set_tests_properties(sculpt_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)
# The Metrics panel's values against `marionette metrics --json`, in the real window.
marionette_add_shell_test(metrics_window ${CMAKE_CURRENT_SOURCE_DIR}/metrics_window_test.sh)
set_tests_properties(metrics_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)

# Dropping files on the window, through XDND as a file manager does (xdnd_drop.cpp is the
# drag source; xdotool cannot drag from outside under Xvfb). X11 comes with libegl-dev.
find_package(X11 REQUIRED)
add_executable(xdnd_drop xdnd_drop.cpp)
target_link_libraries(xdnd_drop PRIVATE X11::X11)
marionette_add_shell_test(drop_window ${CMAKE_CURRENT_SOURCE_DIR}/drop_window_test.sh
  ENV XDND_DROP=$<TARGET_FILE:xdnd_drop>)
set_tests_properties(drop_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600 LABELS window)
