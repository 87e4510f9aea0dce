// Clips as glTF animations, one per clip, named as the clip. Internal to io/gltf/.
//
// Each channel of each track becomes one sampler and one channel on the joint's node, by
// the mapping in gltf_sampler_keys.hpp: step, linear and cubic keys are written exactly,
// translation and scale splines as CUBICSPLINE with their Catmull-Rom tangents (also
// exact), rotation splines resampled as LINEAR within kRotationResampleBound. Where two
// tracks name one joint, the later one's channels win (as when the clip is sampled), since
// glTF allows one channel per node and path. Clips that are not valid (clip_check.hpp) or
// have keys before time 0 (glTF has none) are refused: the writer throws.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"
#include "core/io/gltf/gltf_builder.hpp"

namespace marionette::gltf {

// What the writer approximated, for the command to say.
struct AnimationReport {
    int resampledChannels = 0;  // rotation channels with spline (or mixed) keys, written as LINEAR samples
    int keysIn = 0, keysOut = 0;     // their keys before and after
    double maxRotationError = 0;     // radians, measured against the exact spline while resampling
};

// nodeOfJoint[j]: the node that joint j of the clips' skeleton was written as.
void writeAnimations(GltfBuilder& builder, const std::vector<ClipPtr>& clips, const std::vector<int>& nodeOfJoint,
                     AnimationReport* report = nullptr);

}  // namespace marionette::gltf
