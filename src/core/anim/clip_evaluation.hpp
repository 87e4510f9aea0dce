// Clips evaluated directly, without a sampler: a binary search for each channel's segment,
// then that segment built and evaluated (track_segment.hpp). For one-off values (the curve
// editor's curves, a single `--time`, tests) and as the plain loop the sampling job is
// measured against (bench/bench_anim.cpp). Gives the same values as ClipSampler.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

// The key whose segment holds `time`: the last key at or before it, 0 before the first key.
int segmentIndex(const std::vector<float>& times, float time);

// A channel's value at `time`; before its first key the first value, after its last the last.
// The channel must have at least one key.
Vec3 evaluateChannel(const Keyframes<Vec3>& keys, float time);
Quat evaluateChannel(const Keyframes<Quat>& keys, float time);

// The clip's pose at clip time `time` on `skeleton`: joints and channels the clip leaves out
// keep their rest values. `out` is resized to the skeleton.
void evaluateClip(const Clip& clip, const Skeleton& skeleton, float time, Pose& out);
Pose evaluateClip(const Clip& clip, const Skeleton& skeleton, float time);

// The clip time that plays at `time`: wrapped into [0, duration) when looping (0 for a clip
// without duration); unchanged otherwise, since every track holds its first and last keys.
float clipTime(float time, float duration, bool loop);

}  // namespace marionette
