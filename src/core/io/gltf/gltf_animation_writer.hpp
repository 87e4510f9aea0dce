// Clips as glTF animations. Internal to io/gltf/.
//
// A channel whose keys all interpolate one way that glTF has is written exactly: Step as
// STEP, Linear as LINEAR (rotations: slerp, as glTF's), Cubic as CUBICSPLINE with its
// tangents. Spline keys (and channels that mix kinds) have no glTF equivalent; they are
// sampled by the animation engine's own sampling job and written as LINEAR keys close
// enough together to keep the curve (see docs/formats.md for the spacing).
#pragma once

#include <vector>

#include "core/anim/clip.hpp"
#include "core/io/gltf/gltf_builder.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette::gltf {

// nodeOfJoint[j]: the node that joint j of the clips' skeleton was written as.
void writeAnimations(GltfBuilder& builder, const std::vector<ClipPtr>& clips, const std::vector<int>& nodeOfJoint,
                     const Skeleton* skeleton);

}  // namespace marionette::gltf
