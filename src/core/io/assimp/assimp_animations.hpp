// Assimp's animations (FBX, Collada, ...) as clips. Internal to io/assimp/.
//
// Each aiAnimation becomes one clip, named as in the file (for Collada, `format` "dae", with
// a prefix Assimp 5.2 adds taken off again). A channel (aiNodeAnim) drives the
// joint made from the node of its name; its position, rotation and scale keys keep their own
// times, brought from ticks to seconds with mTicksPerSecond (Assimp's customary 25 when the
// file states none). Assimp does not carry the source's curve types, so every key is linear
// (lerp, shortest-path slerp). The keys replace the node's transform as Assimp's own
// evaluation does (T * R * S), so a sample at a key time is that node transform.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/anim/clip.hpp"
#include "core/math.hpp"

struct aiScene;

namespace marionette::assimp {

// The conversion to glTF's axes and units that the reader put in front of one joint's rest
// (the root's); that joint's keys get it too. `joint` -1: no joint's rest was converted.
struct RootConversion {
    int joint = -1;
    Mat3 linear = Mat3::Identity();   // on translations: axes and units
    Quat rotation = Quat::Identity();  // in front of rotations: the axes
    float scale = 1.0f;               // on scales: the units
};

// What a channel's node name resolves to: the joint, or why it drives none.
constexpr int kNotAJoint = -1;  // a node of the scene outside the skeleton (a mesh node, say)
constexpr int kNoSuchNode = -2;  // no node of the scene has that name

// The clips of every animation in `scene`. Channels whose node is no joint, or no node at
// all, are left out and reported in `warnings` (one line per animation and kind, naming the
// nodes), as are keys that do not come after the previous key of their channel. Keys that
// are not finite, and zero rotations, are refused (InputError naming `source`).
std::vector<ClipPtr> readAnimations(const aiScene& scene, const std::string& source,
                                    const std::function<int(const std::string&)>& jointOfNode,
                                    const RootConversion& root, const std::string& format,
                                    std::vector<std::string>& warnings);

}  // namespace marionette::assimp
