#include "core/anim/sampling_job.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/anim/clip_check.hpp"

namespace marionette {

namespace {

template <class T, class Segment>
void addChannel(const Keyframes<T>& keys, int joint, std::vector<Segment>& pool, auto& channels) {
    if (keys.empty()) return;
    channels.push_back({joint, static_cast<int>(pool.size()), keys.size(), 0});
    for (int i = 0; i < keys.size(); ++i) pool.push_back(makeSegment(keys, i));
}

}  // namespace

ClipSampler::ClipSampler(ClipPtr clip, const Skeleton& skeleton) : clip_(std::move(clip)) {
    if (!clip_) throw std::invalid_argument("no clip to sample");
    const std::string problem = clipProblem(*clip_, skeleton.size());
    if (!problem.empty()) throw std::invalid_argument(problem);
    for (const Joint& j : skeleton.joints()) rest_.push_back(j.rest);
    for (const JointTrack& t : clip_->tracks) {
        addChannel(t.translation, t.joint, vec3Segments_, translations_);
        addChannel(t.rotation, t.joint, quatSegments_, rotations_);
        addChannel(t.scale, t.joint, vec3Segments_, scales_);
    }
}

template <class Segment>
const Segment& ClipSampler::seek(const std::vector<Segment>& pool, Channel& c, float time) {
    const Segment* s = pool.data() + c.first;
    int k = c.cursor;
    const auto search = [&](int lo, int hi) {  // the last segment in [lo, hi) starting at or before time, else lo
        const Segment* after = std::upper_bound(s + lo, s + hi, time, [](float t, const Segment& x) { return t < x.start; });
        return std::max(lo, static_cast<int>(after - s) - 1);
    };
    if (time >= s[k].start) {
        // Forward: playback moves a segment at a time; a longer jump is a search.
        for (int steps = 0; k + 1 < c.count && time >= s[k + 1].start; ++k)
            if (++steps == 4) {
                k = search(k, c.count);
                break;
            }
    } else {
        k = k > 0 && time >= s[k - 1].start ? k - 1 : search(0, k);
    }
    c.cursor = k;
    return s[k];
}

void ClipSampler::sample(float time, Pose& out) {
    if (out.local.size() != rest_.size()) out.local.resize(rest_.size());
    std::copy(rest_.begin(), rest_.end(), out.local.begin());
    for (Channel& c : translations_) out.local[c.joint].translation = seek(vec3Segments_, c, time).at(time);
    for (Channel& c : rotations_) out.local[c.joint].rotation = seek(quatSegments_, c, time).at(time);
    for (Channel& c : scales_) out.local[c.joint].scale = seek(vec3Segments_, c, time).at(time);
}

}  // namespace marionette
