#include "core/anim/clip_edit.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/clip_check.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/track_segment.hpp"

namespace marionette {

namespace {

bool sameTime(float a, float b) { return std::abs(a - b) <= kKeyTimeTolerance; }

JointTrack* trackOf(Clip& clip, int joint) {
    for (JointTrack& t : clip.tracks)
        if (t.joint == joint) return &t;
    return nullptr;
}
const JointTrack* trackOf(const Clip& clip, int joint) { return trackOf(const_cast<Clip&>(clip), joint); }

bool contains(std::span<const int> joints, int j) { return std::find(joints.begin(), joints.end(), j) != joints.end(); }

// The index of the key at `time`, or -1.
template <class T>
int keyAt(const Keyframes<T>& k, float time) {
    for (int i = 0; i < k.size(); ++i)
        if (sameTime(k.times[i], time)) return i;
    return -1;
}

template <class T>
void eraseKey(Keyframes<T>& k, int i) {
    k.times.erase(k.times.begin() + i);
    k.values.erase(k.values.begin() + i);
    if (i < static_cast<int>(k.interpolation.size())) k.interpolation.erase(k.interpolation.begin() + i);
    if (i < static_cast<int>(k.inTangents.size())) k.inTangents.erase(k.inTangents.begin() + i);
    if (i < static_cast<int>(k.outTangents.size())) k.outTangents.erase(k.outTangents.begin() + i);
}

// Inserts or replaces the key at `time`. A cubic channel keeps its tangents' count: a new key
// gets zero tangents.
template <class T>
void putKey(Keyframes<T>& k, float time, const T& value, Interpolation how, const T& zeroTangent) {
    if (k.interpolation.size() != k.times.size()) k.interpolation.assign(k.times.size(), Interpolation::Spline);
    const int at = keyAt(k, time);
    if (at >= 0) {
        k.values[at] = value;
        k.interpolation[at] = how;
        return;
    }
    const auto pos = static_cast<std::size_t>(std::upper_bound(k.times.begin(), k.times.end(), time) - k.times.begin());
    k.times.insert(k.times.begin() + pos, time);
    k.values.insert(k.values.begin() + pos, value);
    k.interpolation.insert(k.interpolation.begin() + pos, how);
    if (!k.inTangents.empty()) k.inTangents.insert(k.inTangents.begin() + pos, zeroTangent);
    if (!k.outTangents.empty()) k.outTangents.insert(k.outTangents.begin() + pos, zeroTangent);
}

template <class T>
void moveKey(Keyframes<T>& k, float from, float to) {
    const int i = keyAt(k, from);
    if (i < 0) return;
    // Not onto or past a neighbour: keys stay in order.
    const float gap = 4 * kKeyTimeTolerance;
    if (i > 0) to = std::max(to, k.times[i - 1] + gap);
    if (i + 1 < k.size()) to = std::min(to, k.times[i + 1] - gap);
    if (i > 0 && i + 1 < k.size() && k.times[i + 1] - k.times[i - 1] <= 2 * gap) return;
    k.times[i] = to;
}

template <class T>
void forEachChannel(JointTrack& t, T&& f) {
    f(t.translation);
    f(t.rotation);
    f(t.scale);
}

void finish(Clip& clip) {
    clip.tracks.erase(std::remove_if(clip.tracks.begin(), clip.tracks.end(),
                                     [](const JointTrack& t) { return t.translation.empty() && t.rotation.empty() && t.scale.empty(); }),
                      clip.tracks.end());
    clip.duration = lastKeyTime(clip);
}

const Quat kZeroQuat(0, 0, 0, 0);

}  // namespace

Clip setKeys(const Clip& clip, const Skeleton& skeleton, std::span<const int> joints, const Pose& pose, float time,
             Interpolation how) {
    Clip out = clip;
    for (int j : joints) {
        const std::vector<float> earlier = keyTimes(out, std::span<const int>(&j, 1));
        JointTrack* t = trackOf(out, j);
        if (!t) {
            out.tracks.push_back({});
            t = &out.tracks.back();
            t->joint = j;
        }
        const Transform& x = pose[j];
        const Transform& rest = skeleton.joint(j).rest;
        // A channel keyed for the first time holds its rest value at the joint's other keys,
        // as it did before: one key must not move the joint at every other time.
        const auto key = [&](auto& channel, const auto& value, const auto& restValue, const auto& zero) {
            if (channel.empty())
                for (float other : earlier) {
                    Interpolation h = Interpolation::Spline;
                    keyInterpolation(out, j, other, h);
                    putKey(channel, other, restValue, h == Interpolation::Cubic ? Interpolation::Spline : h, zero);
                }
            putKey(channel, time, value, how, zero);
        };
        key(t->rotation, x.rotation, rest.rotation, kZeroQuat);
        if (!t->translation.empty() || x.translation != rest.translation)
            key(t->translation, x.translation, rest.translation, Vec3(Vec3::Zero()));
        if (!t->scale.empty() || x.scale != rest.scale) key(t->scale, x.scale, rest.scale, Vec3(Vec3::Zero()));
    }
    finish(out);
    return out;
}

Clip deleteKeys(const Clip& clip, std::span<const int> joints, float time) {
    Clip out = clip;
    for (JointTrack& t : out.tracks)
        if (contains(joints, t.joint))
            forEachChannel(t, [&](auto& k) {
                if (const int i = keyAt(k, time); i >= 0) eraseKey(k, i);
            });
    finish(out);
    return out;
}

Clip moveKeys(const Clip& clip, std::span<const int> joints, float from, float to) {
    Clip out = clip;
    for (JointTrack& t : out.tracks)
        if (contains(joints, t.joint)) forEachChannel(t, [&](auto& k) { moveKey(k, from, to); });
    finish(out);
    return out;
}

Clip setInterpolation(const Clip& clip, std::span<const int> joints, float time, Interpolation how) {
    Clip out = clip;
    for (JointTrack& t : out.tracks)
        if (contains(joints, t.joint))
            forEachChannel(t, [&](auto& k) {
                const int i = keyAt(k, time);
                if (i < 0) return;
                if (k.interpolation.size() != k.times.size()) k.interpolation.assign(k.times.size(), Interpolation::Spline);
                // Cubic needs the file's tangents: only a channel that has them may be cubic.
                if (how == Interpolation::Cubic && k.inTangents.size() != k.times.size()) return;
                k.interpolation[i] = how;
            });
    return out;
}

std::vector<float> keyTimes(const Clip& clip, std::span<const int> joints) {
    std::vector<float> times;
    for (const JointTrack& t : clip.tracks) {
        if (!joints.empty() && !contains(joints, t.joint)) continue;
        for (const auto* k : {&t.translation.times, &t.rotation.times, &t.scale.times}) times.insert(times.end(), k->begin(), k->end());
    }
    std::sort(times.begin(), times.end());
    std::vector<float> unique;
    for (float t : times)
        if (unique.empty() || !sameTime(unique.back(), t)) unique.push_back(t);
    return unique;
}

bool keyInterpolation(const Clip& clip, int joint, float time, Interpolation& how) {
    const JointTrack* t = trackOf(clip, joint);
    if (!t) return false;
    if (const int i = keyAt(t->rotation, time); i >= 0) return how = interpolationOf(t->rotation, i), true;
    if (const int i = keyAt(t->translation, time); i >= 0) return how = interpolationOf(t->translation, i), true;
    if (const int i = keyAt(t->scale, time); i >= 0) return how = interpolationOf(t->scale, i), true;
    return false;
}

bool hasCurve(const Clip& clip, int joint, CurveChannel channel) {
    const JointTrack* t = trackOf(clip, joint);
    return t && !(isRotation(channel) ? t->rotation.empty() : t->translation.empty());
}

float curveValue(const Clip& clip, const Skeleton& skeleton, int joint, CurveChannel channel, float time, const Vec3& hint,
                 Vec3* angles) {
    const JointTrack* t = trackOf(clip, joint);
    const Transform& rest = skeleton.joint(joint).rest;
    const int c = static_cast<int>(channel) % 3;
    if (isRotation(channel)) {
        const Quat q = t && !t->rotation.empty() ? evaluateChannel(t->rotation, time) : rest.rotation;
        const Vec3 e = eulerXYZNear(rest.rotation.conjugate() * q, hint);
        if (angles) *angles = e;
        return e[c];
    }
    return (t && !t->translation.empty() ? evaluateChannel(t->translation, time) : rest.translation)[c];
}

Clip setCurveKey(const Clip& clip, const Skeleton& skeleton, int joint, CurveChannel channel, float time, float newTime,
                 float value) {
    Clip out = clip;
    JointTrack* t = trackOf(out, joint);
    if (!t) return out;
    const int c = static_cast<int>(channel) % 3;
    if (isRotation(channel)) {
        const int i = keyAt(t->rotation, time);
        if (i < 0) return out;
        const Quat rest = skeleton.joint(joint).rest.rotation;
        // The angles nearest the previous key's, so a drag does not flip to the other triple.
        const Vec3 hint = i > 0 ? eulerXYZNear(rest.conjugate() * t->rotation.values[i - 1], Vec3::Zero()) : Vec3::Zero();
        Vec3 e = eulerXYZNear(rest.conjugate() * t->rotation.values[i], hint);
        e[c] = value;
        t->rotation.values[i] = (rest * quatFromEulerXYZ(e)).normalized();
        moveKey(t->rotation, time, newTime);
    } else {
        const int i = keyAt(t->translation, time);
        if (i < 0) return out;
        t->translation.values[i][c] = value;
        moveKey(t->translation, time, newTime);
    }
    finish(out);
    return out;
}

}  // namespace marionette
