// Where mesh IK's examples come from. Whatever the source, an example is a deformed copy
// of the rest mesh (same vertices in the same order, same triangles); after this step the
// skeleton, if there was one, is not used again.
//   - OBJ files with the rest mesh's connectivity;
//   - poses of a character, skinned by any method of the table ("use these poses as
//     examples"): the rest is the character's rest mesh;
//   - frames of a clip made for the character (glTF, BVH, .keys), sampled at chosen times:
//     each frame's pose, skinned the same way.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/meshik/feature_space.hpp"
#include "core/anim/clip.hpp"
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

// The character's mesh at each clip time, skinned by `method`: the clip sampled like
// everywhere else (ClipSampler), a time past either end holding that end's keys unless
// `loop` wraps it into the clip. Examples are named "CLIP at T s". Throws
// std::invalid_argument for an empty list of times, a time that is not finite, a character
// without a mesh, and a clip that does not fit the character's skeleton (clipProblem's words).
std::vector<ExampleMesh> examplesFromClip(const CharacterPtr& character, const ClipPtr& clip,
                                          std::span<const float> times, bool loop, const SkinningMethod& method);

// Where "frames of a clip" may be taken: every key time of the clip (sorted, each once), or
// `count` (>= 1) evenly spaced times from 0 to its duration, both ends included (0 alone
// for one frame or a clip without duration).
std::vector<float> clipKeyFrameTimes(const Clip& clip);
std::vector<float> evenlySpacedFrameTimes(const Clip& clip, int count);

}  // namespace marionette::meshik
