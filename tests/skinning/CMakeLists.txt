# The skinning engine's tests: kernels against a double-precision reference, the packed
# layout, the thread pool, DQS, the method table, and Instance's use of them.
marionette_add_gtest(skinning_tests
  SOURCES
    double_reference.cpp
    kernels_match_reference_test.cpp
    dual_quaternion_test.cpp
    packed_skin_test.cpp
    thread_pool_test.cpp
    instance_skinning_test.cpp
    reader_fast_path_test.cpp
    permuted_slots_users_test.cpp
  LIBS marionette_core)

# `marionette bench`, end to end.
marionette_add_shell_test(bench_cli_end_to_end ${CMAKE_CURRENT_SOURCE_DIR}/bench_cli_test.sh)
