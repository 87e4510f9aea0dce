// glTF 2.0 (.gltf, .glb) as an Asset: one character per skin, the file's animations as
// clips. What is read and how is in docs/formats.md; the pieces are in this folder:
// gltf_document (parsing, tinygltf), gltf_accessors (bounds-checked data), gltf_nodes
// (hierarchy), gltf_skins (skeleton, inverse binds), gltf_meshes (primitives, weights),
// gltf_materials (base colors, textures), gltf_animations (clips).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/io/asset_spec.hpp"

namespace marionette {

// Reads spec.model. Clips are made for the skeleton of the character spec.skin picks.
Asset readGltf(const AssetSpec& spec);

// The same from bytes in memory (external files are refused): the fuzz target's entry.
Asset parseGltf(std::span<const std::uint8_t> bytes, const std::string& source, const AssetSpec& spec = {});

}  // namespace marionette
