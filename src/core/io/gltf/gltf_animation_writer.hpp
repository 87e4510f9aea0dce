// Clips as glTF animations. Internal to io/gltf/.
//
// A channel whose keys all interpolate one way that glTF has is written exactly: Step as
// STEP, Linear as LINEAR (rotations: slerp, as glTF's), Cubic as CUBICSPLINE with its
// tangents. Spline keys (Catmull-Rom, the .keys default) and channels that mix kinds have
// no glTF equivalent: they are refused with that reason (the writer throws). Sampling them
// into LINEAR keys needs the animation engine's sampling job (core/anim/sampling_job on
// main), which this branch does not have yet.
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
