# Automatic weights, built-in characters and the rig linter.
add_executable(weights_tests
  bone_heat_test.cpp
  degenerate_mesh_test.cpp
)
target_link_libraries(weights_tests PRIVATE marionette_core GTest::gtest_main)
target_compile_definitions(weights_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
gtest_discover_tests(weights_tests DISCOVERY_TIMEOUT 60)
