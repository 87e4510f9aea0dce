#include "core/anim/clip_check.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {

bool finite(const Vec3& v) { return v.allFinite(); }
bool finite(const Quat& q) { return q.coeffs().allFinite(); }
bool usable(const Vec3& v) { return finite(v); }
bool usable(const Quat& q) { return finite(q) && q.coeffs().squaredNorm() > 1e-12f; }  // normalizable

template <class T>
std::string channelProblem(const Keyframes<T>& k) {
    const std::size_t n = k.times.size();
    if (k.values.size() != n)
        return std::to_string(k.values.size()) + " values for " + std::to_string(n) + " key times";
    if (!k.interpolation.empty() && k.interpolation.size() != n)
        return std::to_string(k.interpolation.size()) + " interpolations for " + std::to_string(n) + " keys";
    bool cubic = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::string key = "key " + std::to_string(i);
        if (!std::isfinite(k.times[i])) return key + " has a time that is not a number";
        if (i > 0 && !(k.times[i] > k.times[i - 1])) return "key times do not strictly increase at " + key;
        if (!usable(k.values[i])) return key + " has a value that is not finite (or a zero quaternion)";
        cubic = cubic || (i < k.interpolation.size() && k.interpolation[i] == Interpolation::Cubic);
    }
    if (cubic && (k.inTangents.size() != n || k.outTangents.size() != n))
        return "cubic keys need one in and one out tangent per key";
    for (const auto* tangents : {&k.inTangents, &k.outTangents})
        for (std::size_t i = 0; i < tangents->size(); ++i)
            if (!finite((*tangents)[i])) return "key " + std::to_string(i) + " has a tangent that is not finite";
    return {};
}

}  // namespace

std::string clipProblem(const Clip& clip, int jointCount) {
    if (!std::isfinite(clip.duration) || clip.duration < 0)
        return "clip '" + clip.name + "': its duration is negative or not finite";
    for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
        const JointTrack& track = clip.tracks[t];
        const std::string where = "clip '" + clip.name + "', track " + std::to_string(t);
        if (track.joint < 0 || track.joint >= jointCount)
            return where + ": joint " + std::to_string(track.joint) + " is not one of the skeleton's " +
                   std::to_string(jointCount) + " joints";
        for (auto [name, problem] : {std::pair{"translation", channelProblem(track.translation)},
                                     std::pair{"rotation", channelProblem(track.rotation)},
                                     std::pair{"scale", channelProblem(track.scale)}})
            if (!problem.empty()) return where + " (joint " + std::to_string(track.joint) + ") " + name + ": " + problem;
    }
    return {};
}

float lastKeyTime(const Clip& clip) {
    float last = 0;
    for (const JointTrack& t : clip.tracks)
        for (const std::vector<float>* times : {&t.translation.times, &t.rotation.times, &t.scale.times})
            if (!times->empty()) last = std::max(last, times->back());
    return last;
}

}  // namespace marionette
