// The sampling job: a clip and a time in, a Pose out, in the spirit of ozz-animation's
// SamplingJob. Built once per clip and skeleton, it keeps every channel's segments as ready
// cubics (track_segment.hpp) and a cursor per channel, so playing forward (or scrubbing a
// little) finds each segment in a step or two instead of a search, and a call allocates
// nothing once `out` has the skeleton's size.
//
//     ClipSampler sampler(clip, character.skeleton);   // validates the clip (clip_check.hpp)
//     for (float t = 0; t < clip->duration; t += 1 / 30.0f) sampler.sample(t, pose);
//
// Joints and channels the clip does not animate keep their rest values. Before a channel's
// first key it holds the first key's value, after its last the last key's; looping is the
// caller's choice of time (clipTime in clip_evaluation.hpp). The values are those of
// evaluateClip (the direct, searching evaluation), to the last bit.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"
#include "core/anim/track_segment.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

class ClipSampler {
public:
    ClipSampler() = default;
    // Throws std::invalid_argument (clipProblem's words) when the clip does not fit the skeleton.
    ClipSampler(ClipPtr clip, const Skeleton& skeleton);

    // The pose at clip time `time` (seconds). Any time is fine: far jumps fall back to a
    // binary search. `out` is resized to the skeleton when its size differs.
    void sample(float time, Pose& out);

    const ClipPtr& clip() const { return clip_; }
    bool empty() const { return !clip_; }
    int jointCount() const { return static_cast<int>(rest_.size()); }

private:
    struct Channel {
        int joint = 0;
        int first = 0, count = 0;  // its segments in the pool, one per key
        int cursor = 0;            // the segment the last sample used
    };
    template <class Segment>
    static const Segment& seek(const std::vector<Segment>& pool, Channel& channel, float time);

    ClipPtr clip_;
    std::vector<Transform> rest_;
    std::vector<Channel> translations_, rotations_, scales_;
    std::vector<Vec3Segment> vec3Segments_;  // translations' and scales'
    std::vector<QuatSegment> quatSegments_;
};

}  // namespace marionette
