# The viewer's tests: its rules without a window (app_tests), and the real window under
# Xvfb, driven by real key and mouse events (viewer_window_test.sh).
add_executable(app_tests
  viewer_document_test.cpp
  joint_selection_test.cpp
  key_bindings_test.cpp
  directory_listing_test.cpp
  auto_weights_job_test.cpp
)
target_link_libraries(app_tests PRIVATE marionette_app_model GTest::gtest_main)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)

# The window itself: needs the viewer built, Xvfb, xdotool and ImageMagick (scripts/install-deps.sh test).
if(TARGET marionette_app)
  add_test(NAME viewer_window
    COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette>
            RUN_VIEWER=${PROJECT_SOURCE_DIR}/scripts/run-viewer.sh
            bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_window_test.sh)
  # Several windows at once would fight over the CPU and make each one slow, not wrong;
  # it still runs alone to keep the rest of `make test` quick.
  set_tests_properties(viewer_window PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
endif()
