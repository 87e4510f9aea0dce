# core/io/gltf: glTF 2.0 in and out, read with tinygltf (Debian's libtinygltf-dev).
# Paths are relative to src/core. A new file here: one line.
target_sources(marionette_core PRIVATE
  io/gltf/gltf_document.cpp
  io/gltf/gltf_accessors.cpp
  io/gltf/gltf_nodes.cpp
  io/gltf/gltf_skins.cpp
  io/gltf/gltf_materials.cpp
  io/gltf/gltf_meshes.cpp
  io/gltf/gltf_animations.cpp
  io/gltf/gltf_reader.cpp
  io/gltf/gltf_builder.cpp
  io/gltf/gltf_writer.cpp
  io/gltf/gltf_animation_writer.cpp
  io/gltf/gltf_sampler_keys.cpp
  io/gltf/gltf_rotation_resampling.cpp
  io/gltf/gltf_format.cpp
)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(marionette_core PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
