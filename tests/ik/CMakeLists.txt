# Inverse kinematics: the solvers, chains, joint limits and their files.
marionette_add_gtest(ik_tests
  SOURCES
    solvers_test.cpp
    limits_test.cpp
  LIBS marionette_core)

# No solver allocates per call: its own binary, which replaces the global operator new.
if(NOT MARIONETTE_SANITIZE)
  marionette_add_gtest(ik_allocation_tests SOURCES no_allocation_test.cpp LIBS marionette_core)
endif()
