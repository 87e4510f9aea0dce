// One channel of a clip as the keys of one glTF animation sampler. glTF allows one sampler
// per node and path in an animation, and one interpolation per sampler, so each channel
// becomes one sampler whatever its segments mix (the mapping, per channel):
//
//   translation, scale: every segment step: STEP. Step and linear only: LINEAR. Any spline
//     or cubic segment: CUBICSPLINE, key by key: a spline segment's tangents are its
//     Catmull-Rom dp/dt at both keys (splineTangent), a cubic one's are the file's, a linear
//     one's both the chord's slope. glTF stores tangents per second and scales them by the
//     segment's duration when it plays (spec, Appendix C), exactly as track_segment.cpp
//     builds its Hermite, so all of these are the clip's own curves.
//   rotation: every segment step: STEP; linear: LINEAR (both slerp); cubic (glTF's own
//     CUBICSPLINE, tangents and all): CUBICSPLINE. Anything else, i.e. spline segments or a
//     mix: LINEAR, resampled within kRotationResampleBound (gltf_rotation_resampling.hpp),
//     the one approximation of the mapping.
//
// A step segment inside a LINEAR or CUBICSPLINE sampler is its key and a hold key one float
// below the next key's time: exact at every float time. Internal to io/gltf/.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"

namespace marionette::gltf {

struct SamplerKeys {
    const char* interpolation = "LINEAR";  // STEP, LINEAR or CUBICSPLINE
    std::vector<float> times;
    std::vector<float> values;   // per key x y z [w], or in-tangent, value, out-tangent for CUBICSPLINE
    bool resampled = false;      // a rotation resampled as LINEAR
    double maxMeasuredError = 0; // then: the largest angle (radians) measured against the exact spline
};

// `keys`: a valid channel (clip_check.hpp) with at least one key.
SamplerKeys samplerKeys(const Keyframes<Vec3>& keys);
SamplerKeys samplerKeys(const Keyframes<Quat>& keys);

}  // namespace marionette::gltf
