# The skinning engine's tests: kernels against a double-precision reference, the packed
# layout, the thread pool, DQS, and PosedCharacter's use of them.
add_executable(skinning_tests
  double_reference.cpp
  kernels_match_reference_test.cpp
  dual_quaternion_test.cpp
  packed_skin_test.cpp
  thread_pool_test.cpp
  posed_character_skinning_test.cpp
  reader_fast_path_test.cpp
)
target_link_libraries(skinning_tests PRIVATE marionette_core GTest::gtest_main)
target_include_directories(skinning_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_compile_definitions(skinning_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
gtest_discover_tests(skinning_tests DISCOVERY_TIMEOUT 60)

# `marionette bench`, end to end.
add_test(NAME bench_cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh)
