#include "core/anim/clip_evaluation.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/track_segment.hpp"

namespace marionette {

int segmentIndex(const std::vector<float>& times, float time) {
    const auto after = std::upper_bound(times.begin(), times.end(), time);
    return after == times.begin() ? 0 : static_cast<int>(after - times.begin()) - 1;
}

Vec3 evaluateChannel(const Keyframes<Vec3>& keys, float time) {
    return makeSegment(keys, segmentIndex(keys.times, time)).at(time);
}

Quat evaluateChannel(const Keyframes<Quat>& keys, float time) {
    return makeSegment(keys, segmentIndex(keys.times, time)).at(time);
}

void evaluateClip(const Clip& clip, const Skeleton& skeleton, float time, Pose& out) {
    out.local.resize(static_cast<std::size_t>(skeleton.size()));
    for (int j = 0; j < skeleton.size(); ++j) out.local[j] = skeleton.joint(j).rest;
    for (const JointTrack& track : clip.tracks) {
        Transform& t = out.local[track.joint];
        if (!track.translation.empty()) t.translation = evaluateChannel(track.translation, time);
        if (!track.rotation.empty()) t.rotation = evaluateChannel(track.rotation, time);
        if (!track.scale.empty()) t.scale = evaluateChannel(track.scale, time);
    }
}

Pose evaluateClip(const Clip& clip, const Skeleton& skeleton, float time) {
    Pose pose;
    evaluateClip(clip, skeleton, time, pose);
    return pose;
}

float clipTime(float time, float duration, bool loop) {
    if (!loop) return time;
    if (!(duration > 0)) return 0;
    float t = std::fmod(time, duration);
    if (t < 0) t += duration;
    return t >= duration ? 0.0f : t;  // fmod of a negative time can round up to duration
}

}  // namespace marionette
