// FBX, Collada and the other formats Assimp reads (Debian's libassimp-dev), as an Asset:
// one character with the skeleton the meshes' bones name, the skinned meshes with their
// weights and inverse binds (Assimp's bone offset matrices), the meshes that hang rigidly
// under a joint, materials with diffuse color and texture, and the animations as clips.
//
// The skeleton: the nodes the bones name, the nodes above them (they move them), and the
// nodes below them that carry no mesh (end markers), in depth-first node order. Units and
// up axis are brought to glTF's convention, Y up and meters: Collada's Assimp converts
// itself (from <unit> and <up_axis>); FBX's stated axes and UnitScaleFactor are applied at
// the root here. `info` states both (Asset::facts).
#pragma once

#include <string>
#include <vector>

#include "core/io/asset_spec.hpp"

struct aiScene;

namespace marionette {

Asset readAssimp(const AssetSpec& spec);

// The same from a scene already in memory (what readAssimp does once Assimp has read the
// file): `spec.model` names the source in messages, and its extension says whose units
// and axes these are. For tests that need a scene no exporter writes.
Asset readAssimpScene(const aiScene& scene, const AssetSpec& spec);

// The lower-case extensions (".fbx", ".dae", ...) Assimp reads and no other reader claims.
std::vector<std::string> assimpExtensions();

}  // namespace marionette
