# libFuzzer targets, one per reader listed in fuzz/targets.txt, and one for a whole character
# (all readers, skinning). Built by `make fuzz` (clang, -DMARIONETTE_FUZZ=ON
# -DMARIONETTE_SANITIZE=ON): the top CMakeLists.txt then instruments every library for
# coverage (-fsanitize=fuzzer-no-link) and ASan+UBSan; the targets link libFuzzer's main.
# The same sources are replayed over the regression corpus by tests/fuzz in every build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MARIONETTE_FUZZ needs clang: configure with CXX=clang++ (or run make fuzz)")
endif()

include(${PROJECT_SOURCE_DIR}/fuzz/targets.cmake)
set(fuzz_targets)
foreach(reader IN LISTS MARIONETTE_FUZZ_READERS)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE marionette_core)
  target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
  list(APPEND fuzz_targets fuzz_${reader})
endforeach()
# `cmake --build BUILD --target fuzzers` builds only these (make fuzz does).
add_custom_target(fuzzers DEPENDS ${fuzz_targets})
