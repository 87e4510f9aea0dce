// Where mesh IK's examples come from. Whatever the source, an example is a deformed copy
// of the rest mesh (same vertices in the same order, same triangles); after this step the
// skeleton, if there was one, is not used again.
//   - OBJ files with the rest mesh's connectivity;
//   - poses of a character, skinned by any method of the table ("use these poses as
//     examples"): the rest is the character's rest mesh.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/meshik/feature_space.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette::meshik {

// Throws InputError naming `exampleSource` when `example` is not a deformed copy of `rest`
// (another vertex count, or another triangle anywhere), and when it has a non-finite vertex.
void checkSameConnectivity(const Mesh& rest, const std::string& restSource, const Mesh& example,
                           const std::string& exampleSource);

// Reads each OBJ file and checks it against the rest mesh. The examples are named by their files.
std::vector<ExampleMesh> examplesFromObjFiles(const Mesh& rest, const std::string& restSource,
                                              std::span<const std::string> paths);

// The character's mesh under each pose, skinned by `method`; names[i] names pose i (empty
// names become "pose 1", "pose 2", ...).
std::vector<ExampleMesh> examplesFromPoses(const CharacterPtr& character, std::span<const Pose> poses,
                                           const std::vector<std::string>& names, const SkinningMethod& method);

}  // namespace marionette::meshik
