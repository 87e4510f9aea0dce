// glTF animations as clips (core/anim/clip.hpp): one clip per animation, named as in the
// file, one track per animated joint, keys exactly as the file has them (LINEAR, STEP, and
// CUBICSPLINE with its in and out tangents). Channels that move a node outside the
// character's skeleton, and morph target weights, are left out and counted.
// Internal to io/gltf/.
#pragma once

#include <string>
#include <vector>

#include "core/anim/clip.hpp"
#include "core/io/gltf/gltf_accessors.hpp"

namespace marionette::gltf {

struct ClipReport {
    int skippedChannels = 0;  // channels on nodes that are not joints of the character
    int morphChannels = 0;    // "weights" channels (morph targets, not read)
};

// jointOfNode: the character's joint for each node (-1: none).
std::vector<ClipPtr> readClips(const Document& doc, const Accessors& accessors, const std::vector<int>& jointOfNode,
                               ClipReport& report);

}  // namespace marionette::gltf
