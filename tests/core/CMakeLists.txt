# Core tests: one executable, one file per concept.
add_executable(core_tests
  matrix_stack_test.cpp
  math_test.cpp
  skeleton_test.cpp
  skel_reader_test.cpp
  obj_reader_test.cpp
  attach_reader_test.cpp
  pose_io_test.cpp
  skinning_test.cpp
  course_models_test.cpp
  builtin_test.cpp
  atomic_file_test.cpp
)
target_link_libraries(core_tests PRIVATE marionette_core GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The command line, end to end: runs the real binary.
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/../cli/cli_test.sh)
