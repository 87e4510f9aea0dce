# The fuzz targets' regression corpus, replayed through the normal build: the inputs that
# once found a bug (regressions/<reader>/), the seeds (fuzz/corpus/<reader>/) and the
# course's sample files all go through the same LLVMFuzzerTestOneInput as under libFuzzer.
set(fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
set(skel_ext skel)
set(obj_ext obj)
set(attach_ext attach)
set(pose_ext pose)
set(character_ext none)
foreach(reader skel obj attach pose character)
  add_executable(fuzz_replay_${reader} replay_main.cpp ${fuzz_dir}/fuzz_${reader}.cpp)
  target_include_directories(fuzz_replay_${reader} PRIVATE ${fuzz_dir})
  target_link_libraries(fuzz_replay_${reader} PRIVATE marionette_core)
  set(inputs ${fuzz_dir}/corpus/${reader})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
  endif()
  file(GLOB course_inputs ${MARIONETTE_COURSE_DATA}/*.${${reader}_ext})
  add_test(NAME fuzz_corpus_${reader} COMMAND fuzz_replay_${reader} ${inputs} ${course_inputs})
endforeach()

# Limits real files hit: deep chains, megabyte lines, edge numbers, huge indices.
add_executable(limits_tests limits_test.cpp)
target_link_libraries(limits_tests PRIVATE marionette_core GTest::gtest_main)
target_compile_definitions(limits_tests PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
gtest_discover_tests(limits_tests DISCOVERY_TIMEOUT 60)

# Nothing lost: failed writes leave the old file, successful ones keep its permissions.
add_executable(nothing_lost_tests nothing_lost_test.cpp)
target_link_libraries(nothing_lost_tests PRIVATE marionette_core GTest::gtest_main)
gtest_discover_tests(nothing_lost_tests DISCOVERY_TIMEOUT 60)
