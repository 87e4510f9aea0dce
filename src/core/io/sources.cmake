# core/io: files in and out, through the format registry (one folder per format).
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  io/text_scanner.cpp
  io/atomic_file.cpp
  io/number_format.cpp
  io/pose_file.cpp
  io/asset_spec.cpp
  io/format_registry.cpp
  io/builtin_format.cpp
  io/course/course_format.cpp
  io/course/course_writer.cpp
  io/course/skel_reader.cpp
  io/course/attach_reader.cpp
  io/obj/obj_reader.cpp
  io/obj/obj_writer.cpp
  io/obj/obj_format.cpp
  io/keys/keys_file.cpp
  io/keys/keys_format.cpp
  io/bvh/bvh_reader.cpp
  io/bvh/bvh_format.cpp
  io/limits/limits_file.cpp
  io/obj/obj_materials.cpp
  io/image_file.cpp
  io/mapped_file.cpp
  io/file_text.cpp
  io/rest_binding.cpp
)

# Scene files (.scene, JSON): several placed characters, camera, light, floor. The cache
# loads each model once for every instance that names it.
find_package(nlohmann_json 3 REQUIRED)
target_sources(marionette_core PRIVATE
  io/asset_cache.cpp
  io/scene/scene_file_reader.cpp
  io/scene/scene_file_writer.cpp
  io/scene/scene_loader.cpp
)
target_link_libraries(marionette_core PRIVATE nlohmann_json::nlohmann_json)
# Images for textures (stb_image), in the core: no GL needed to read them.
pkg_check_modules(CORE_STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(marionette_core PRIVATE PkgConfig::CORE_STB)
include(${CMAKE_CURRENT_LIST_DIR}/gltf/sources.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/assimp/sources.cmake)
