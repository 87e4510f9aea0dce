# Mesh-based inverse kinematics (src/core/meshik, docs/mesh-ik.md).
marionette_add_gtest(meshik_tests
  SOURCES
    rotation_log_test.cpp
    features_test.cpp
    meshik_solver_test.cpp
    handles_file_test.cpp
    meshik_session_test.cpp
    clip_examples_test.cpp
  LIBS marionette_core)
marionette_add_shell_test(meshik_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/meshik_cli_test.sh)
marionette_add_shell_test(meshik_clip_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/meshik_clip_cli_test.sh)

# The viewer's mesh IK tool, headless through the Tool interface (tests/app/meshik_window_test.sh
# drives it in the real window under Xvfb).
if(MARIONETTE_GUI)
  marionette_add_gtest(meshik_tool_tests SOURCES mesh_ik_tool_test.cpp LIBS marionette_app)
endif()
