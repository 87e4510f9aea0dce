# Google Benchmark binaries (`make bench` runs every bench_* in the build's bin/).
find_package(benchmark REQUIRED)

add_executable(bench_skinning bench_skinning.cpp)
target_link_libraries(bench_skinning PRIVATE marionette_core benchmark::benchmark)

add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_io PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")

# The deformers (cor, mush, psd) against the LBS kernel in the same run (docs/performance.md).
add_executable(bench_deformers bench_deformers.cpp)
target_link_libraries(bench_deformers PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_deformers PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
add_executable(bench_anim bench_anim.cpp)
target_link_libraries(bench_anim PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_anim PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
add_executable(bench_meshik bench_meshik.cpp)
target_link_libraries(bench_meshik PRIVATE marionette_core benchmark::benchmark)
target_include_directories(bench_meshik PRIVATE ${PROJECT_SOURCE_DIR}/tests/meshik)
target_compile_definitions(bench_meshik PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_ik PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")

# PackedSkin's slot orders (mesh order, by joint set) on Model1 and a random rig.
add_executable(bench_slot_order bench_slot_order.cpp)
target_link_libraries(bench_slot_order PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_slot_order PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
