// Editing a clip key by key, as the viewer's timeline and curve editor do. Clips are shared
// and immutable (ClipPtr), so every edit returns a new clip; each keeps what clipProblem
// checks (key times strictly increase) and sets the duration to the last key's time.
//
// A key is addressed by joint and time: two times within kKeyTimeTolerance are one key.
// Setting a joint's key keys its rotation, and its translation and scale where they leave
// the rest or are keyed already, so a joint that only turns gets no flat translation curve.
#pragma once

#include <span>
#include <vector>

#include "core/anim/clip.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

inline constexpr float kKeyTimeTolerance = 1e-5f;

// Keys `joints` at `time` with their transforms in `pose` (replacing keys at that time), the
// new keys interpolating by `how` to their next key.
Clip setKeys(const Clip& clip, const Skeleton& skeleton, std::span<const int> joints, const Pose& pose, float time,
             Interpolation how = Interpolation::Spline);
// Removes every key of `joints` at `time`; a joint left with no keys loses its track.
Clip deleteKeys(const Clip& clip, std::span<const int> joints, float time);
// Moves the keys of `joints` at `from` to `to`. A key stops short of its neighbours (it may
// not pass another key of its channel); returns the clip unchanged when nothing is there.
Clip moveKeys(const Clip& clip, std::span<const int> joints, float from, float to);
// The interpolation of `joints`' keys at `time`, to their next keys.
Clip setInterpolation(const Clip& clip, std::span<const int> joints, float time, Interpolation how);

// Every key time of `joints` (all of them when `joints` is empty), sorted, each once.
std::vector<float> keyTimes(const Clip& clip, std::span<const int> joints = {});
// The interpolation of joint's first channel keyed at `time`, if it has a key there.
bool keyInterpolation(const Clip& clip, int joint, float time, Interpolation& how);

// What the curve editor draws for a joint: its rotation as the sliders' three angles (on top
// of the rest rotation), and its translation.
enum class CurveChannel { Rx, Ry, Rz, Tx, Ty, Tz };
inline bool isRotation(CurveChannel c) { return c <= CurveChannel::Rz; }

// The channel's value at `time` (angles near `hint`, the previous sample's, so a curve does
// not jump by 2 pi).
float curveValue(const Clip& clip, const Skeleton& skeleton, int joint, CurveChannel channel, float time,
                 const Vec3& hint = Vec3::Zero(), Vec3* angles = nullptr);
// Whether the joint has keys for the channel (rotation or translation).
bool hasCurve(const Clip& clip, int joint, CurveChannel channel);
// Drags one key of one curve: the key of `joint` at `time` moves to `newTime` and its
// channel value becomes `value` (the other two angles kept).
Clip setCurveKey(const Clip& clip, const Skeleton& skeleton, int joint, CurveChannel channel, float time, float newTime,
                 float value);

}  // namespace marionette
