# The interchange formats: glTF in and out, Assimp's formats in, textures, convert.
# Every glTF the tests export is kept in gltf-exports/ for the validator test, which runs
# after them (the gltf_exports fixture).
set(gltf_exports ${CMAKE_CURRENT_BINARY_DIR}/gltf-exports)
find_package(nlohmann_json 3 REQUIRED)
marionette_add_gtest(io_tests
  SOURCES
    test_gltf.cpp
    gltf_reader_test.cpp
    gltf_round_trip_test.cpp
  LIBS marionette_core nlohmann_json::nlohmann_json
  ENVIRONMENT MARIONETTE_GLTF_EXPORTS=${gltf_exports})

# The hand-made files on disk, for the shell tests and the validator.
add_executable(write_test_gltf write_test_gltf.cpp test_gltf.cpp)
target_link_libraries(write_test_gltf PRIVATE marionette_core nlohmann_json::nlohmann_json)
