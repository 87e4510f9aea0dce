# Mesh-based inverse kinematics (src/core/meshik, docs/mesh-ik.md).
marionette_add_gtest(meshik_tests
  SOURCES
    rotation_log_test.cpp
    features_test.cpp
    meshik_solver_test.cpp
  LIBS marionette_core)
