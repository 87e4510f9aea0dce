# Inverse kinematics: the solvers, chains, joint limits and their files, picking.
marionette_add_gtest(ik_tests
  SOURCES
    solvers_test.cpp
    limits_test.cpp
    picking_test.cpp
  LIBS marionette_core)

# Picking against rendered pixels, under CPU and GPU skinning (offscreen EGL).
if(MARIONETTE_GUI)
  marionette_add_gtest(ik_render_tests SOURCES picking_render_test.cpp LIBS marionette_render)
endif()

# No solver allocates per call: its own binary, which replaces the global operator new.
if(NOT MARIONETTE_SANITIZE)
  marionette_add_gtest(ik_allocation_tests SOURCES no_allocation_test.cpp LIBS marionette_core)
endif()

# `marionette ik` end to end: runs the real binary.
marionette_add_shell_test(ik_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/ik_cli_test.sh)
