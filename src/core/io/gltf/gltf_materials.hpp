// glTF materials as Marionette's: the metallic-roughness base color factor and base color
// texture (decoded here, once per image, shared by every material and character that uses
// it). Other maps (normal, occlusion, emission) are not read. Internal to io/gltf/.
#pragma once

#include <string>
#include <vector>

#include "core/io/gltf/gltf_document.hpp"
#include "core/rig/material.hpp"

namespace marionette::gltf {

// Every material of the file, in file order. A texture that cannot be decoded leaves its
// material untextured and adds a warning; the file still loads.
std::vector<Material> readMaterials(const Document& doc, std::vector<std::string>& warnings);

// The TEXCOORD_n set a material's base color texture reads (0 without one).
int baseColorUvSet(const Document& doc, int material);

}  // namespace marionette::gltf
