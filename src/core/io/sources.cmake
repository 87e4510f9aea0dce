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
  io/course/skel_reader.cpp
  io/course/attach_reader.cpp
  io/obj/obj_reader.cpp
  io/obj/obj_writer.cpp
  io/obj/obj_format.cpp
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
