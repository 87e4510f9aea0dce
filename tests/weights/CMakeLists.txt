# Automatic weights, built-in characters and the rig linter.
add_executable(weights_tests
  bone_heat_test.cpp
  degenerate_mesh_test.cpp
  rig_check_test.cpp
  builtin_characters_test.cpp
  weight_agreement_test.cpp
)
target_link_libraries(weights_tests PRIVATE marionette_core GTest::gtest_main)
target_compile_definitions(weights_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
gtest_discover_tests(weights_tests DISCOVERY_TIMEOUT 60)

# `marionette weights` and `marionette check`, end to end: runs the real binary.
add_test(NAME weights_cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/weights_cli_test.sh)
