# The fuzz targets' regression corpus, replayed through the normal build: the inputs that
# once found a bug (regressions/<reader>/), the seeds (fuzz/corpus/<reader>/) and the
# course's sample files all go through the same LLVMFuzzerTestOneInput as under libFuzzer.
set(fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
foreach(reader IN LISTS MARIONETTE_FUZZ_READERS)
  add_executable(fuzz_replay_${reader} replay_main.cpp ${fuzz_dir}/fuzz_${reader}.cpp)
  target_include_directories(fuzz_replay_${reader} PRIVATE ${fuzz_dir})
  target_link_libraries(fuzz_replay_${reader} PRIVATE marionette_core)
  # A reader's regressions/ folder exists once a fuzzer has found something in it.
  set(inputs ${fuzz_dir}/corpus/${reader})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${reader})
  endif()
  file(GLOB course_inputs ${MARIONETTE_COURSE_DATA}/*.${${reader}_ext})
  add_test(NAME fuzz_corpus_${reader} COMMAND fuzz_replay_${reader} ${inputs} ${course_inputs})
endforeach()

# Limits real files hit: deep chains, megabyte lines, edge numbers, huge indices.
marionette_add_gtest(limits_tests SOURCES limits_test.cpp LIBS marionette_core)

# Nothing lost: failed writes leave the old file, successful ones keep its permissions.
marionette_add_gtest(nothing_lost_tests SOURCES nothing_lost_test.cpp LIBS marionette_core)
