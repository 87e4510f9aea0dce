// A rotation channel as slerp keys, for the glTF writer: Marionette's quaternion spline
// (track_segment.hpp: a Hermite in each segment's rotation chart) is not glTF's
// CUBICSPLINE, which is a Hermite on the four quaternion components, so a channel with
// spline segments is resampled. Step and linear segments stay exact (a step as its key plus
// a hold key one float below the next key's time: no float time lies between the two, so the
// jump is as sharp as the clip's). Spline and cubic segments are bisected until slerp between
// neighbouring samples stays within the tolerance of the exact segment, measured at interior
// points of every final interval. Internal to io/gltf/.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"

namespace marionette::gltf {

// The bound the writer keeps resampled rotations within, in radians (docs/formats.md).
inline constexpr double kRotationResampleBound = 1e-4;

struct ResampledRotation {
    std::vector<float> times;    // strictly increasing
    std::vector<Quat> values;    // unit, each in the same hemisphere as the one before
    bool resampled = false;      // samples were added inside spline or cubic segments
    double maxMeasuredError = 0; // the largest angle found between slerp and the exact segment
};

// The angle (radians) of the rotation between a and b.
double angleBetween(const Quat& a, const Quat& b);

// `keys` (a valid channel, clip_check.hpp) as LINEAR keys that stay within `bound` radians
// of it at every time.
ResampledRotation resampleAsSlerp(const Keyframes<Quat>& keys, double bound = kRotationResampleBound);

}  // namespace marionette::gltf
