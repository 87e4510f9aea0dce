# Google Benchmark binaries (`make bench` runs every bench_* in the build's bin/).
find_package(benchmark REQUIRED)

add_executable(bench_skinning bench_skinning.cpp)
target_link_libraries(bench_skinning PRIVATE marionette_core benchmark::benchmark)

add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_io PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")

add_executable(bench_ik bench_ik.cpp)
target_link_libraries(bench_ik PRIVATE marionette_core benchmark::benchmark)
target_compile_definitions(bench_ik PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
