# The interchange formats: glTF in and out, Assimp's formats in, textures, convert.
#
# Every glTF the tests export is kept in gltf-exports/ and checked by the Khronos glTF
# Validator afterwards: the exporting tests need the folder emptied first (fixture
# gltf_exports_clean) and the validator needs them done (fixture gltf_exports).
set(gltf_exports ${CMAKE_CURRENT_BINARY_DIR}/gltf-exports)
set(exporter_properties FIXTURES_SETUP gltf_exports FIXTURES_REQUIRED gltf_exports_clean)
add_test(NAME gltf_exports_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${gltf_exports})
set_tests_properties(gltf_exports_clean PROPERTIES FIXTURES_SETUP gltf_exports_clean)

find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
marionette_add_gtest(io_tests
  SOURCES
    test_gltf.cpp
    gltf_reader_test.cpp
    gltf_round_trip_test.cpp
    gltf_animation_export_test.cpp
    assimp_test.cpp
    obj_materials_test.cpp
    file_text_test.cpp
  LIBS marionette_core nlohmann_json::nlohmann_json assimp::assimp
  ENVIRONMENT MARIONETTE_GLTF_EXPORTS=${gltf_exports}
  PROPERTIES ${exporter_properties})

# Assimp's animations as clips: a hand-written Collada file (data/) and scenes built in memory.
marionette_add_gtest(assimp_animation_tests SOURCES assimp_animation_test.cpp LIBS marionette_core assimp::assimp)
target_compile_definitions(assimp_animation_tests PRIVATE MARIONETTE_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The hand-made files on disk, for the shell tests and the validator.
add_executable(write_test_gltf write_test_gltf.cpp test_gltf.cpp)
target_link_libraries(write_test_gltf PRIVATE marionette_core nlohmann_json::nlohmann_json)
set(io_env WRITE_TEST_GLTF=$<TARGET_FILE:write_test_gltf> MARIONETTE_GLTF_EXPORTS=${gltf_exports})

# convert, info, pose -o, weights -o, --skin and the errors, through the real binary.
marionette_add_shell_test(interchange_cli ${CMAKE_CURRENT_SOURCE_DIR}/interchange_cli_test.sh ENV ${io_env})
set_tests_properties(interchange_cli PROPERTIES ${exporter_properties})

# Clips out to glTF: convert --anim, a model's own clips, retarget -o OUT.glb, played back.
marionette_add_shell_test(gltf_animation_cli ${CMAKE_CURRENT_SOURCE_DIR}/gltf_animation_cli_test.sh
  ENV ${io_env} ANIM_DATA=${PROJECT_SOURCE_DIR}/tests/anim/data)
set_tests_properties(gltf_animation_cli PROPERTIES ${exporter_properties})

# The Khronos glTF Validator on everything exported: 0 errors, 0 warnings. It installs the
# validator (scripts/install-gltf-validator.sh) into the repository's .cache/npm if needed.
marionette_add_shell_test(gltf_validator ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validator_test.sh
  ENV ${io_env} VALIDATOR_DIR=${PROJECT_SOURCE_DIR}/.cache/npm
      INSTALL_VALIDATOR=${PROJECT_SOURCE_DIR}/scripts/install-gltf-validator.sh
      VALIDATE_SCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.cjs)
set_tests_properties(gltf_validator PROPERTIES FIXTURES_REQUIRED gltf_exports)

# Textures through `render`: --texture IMG, --no-textures, a glb's own texture (real pixels).
marionette_add_shell_test(texture_cli ${CMAKE_CURRENT_SOURCE_DIR}/texture_cli_test.sh)

# Assimp's clips through joints, pose and render (--anim FILE.dae --clip C --time T).
marionette_add_shell_test(assimp_animation_cli ${CMAKE_CURRENT_SOURCE_DIR}/assimp_animation_cli_test.sh
  ENV IO_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data)
