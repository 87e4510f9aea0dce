// What a clip must be before it is sampled: the rules every reader's clips meet, checked once
// when a sampler is built (never per sample).
#pragma once

#include <string>

#include "core/anim/clip.hpp"

namespace marionette {

// "" when `clip` can be sampled on a skeleton of `jointCount` joints; otherwise what is wrong,
// naming the track and channel: a joint out of range, key times that are not finite or not
// strictly increasing, value or interpolation counts that differ from the key count, values
// that are not finite, a zero quaternion, cubic keys without their tangents, a negative or
// non-finite duration. Two tracks may name one joint: the later one's channels win.
std::string clipProblem(const Clip& clip, int jointCount);

// The latest key time of any channel (0 for a clip without keys).
float lastKeyTime(const Clip& clip);

}  // namespace marionette
