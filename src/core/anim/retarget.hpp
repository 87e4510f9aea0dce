// Retargeting: a clip made for one skeleton, carried onto another with a different rest pose
// and proportions.
//
// Rotations go over as world-space deltas from each rest pose: where the source joint turns
// by D = W_s(t) * W_s,rest^-1 in the world, the target joint it drives turns by the same D
// from its own rest, W_t(t) = D * W_t,rest. A clip made on a T-pose thus raises an A-pose
// character's arm by as much as it raised the source's, from where that arm rests. Target
// joints driven by nothing keep their rest rotation and follow their parents.
//
// Translation: a target joint with no driven ancestor (the hips, usually the root) moves by
// its source joint's world displacement from rest, scaled by the ratio of the two skeletons'
// hip heights (that joint's rest height above the lowest joint of each rest pose). Other
// driven joints whose source translation moves off its rest move by the same scaled offset,
// turned into their parent's rest frame; scale keys carry over as ratios to the rest scale.
//
// Where one source channel alone drives a target channel (the usual case: the parent drives
// the parent), the target's keys are the source's keys mapped by a constant rotation or
// affine map, with the same times and interpolation, which every interpolation here commutes
// with: the result is exact, and a clip retargeted onto its own skeleton comes out the same.
// Otherwise the target channel is sampled at every key time of the source channels it
// depends on (exact there, interpolated between).
#pragma once

#include <string>

#include "core/anim/clip.hpp"
#include "core/anim/joint_map.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

struct RetargetReport {
    int drivenJoints = 0;      // target joints with a source joint
    float heightRatio = 1.0f;  // target hip height / source hip height
    int hips = -1;             // the target joint the ratio was measured at
    int exactChannels = 0, resampledChannels = 0;
};

// The hip height of `skeleton` at joint `hips`: its rest height (y) above the lowest joint.
float hipHeight(const Skeleton& skeleton, int hips);

// `clip` (made for `source`, validated: clip_check.hpp) on `target`, through `map`. Throws
// std::invalid_argument when the map drives no target joint.
Clip retargetClip(const Clip& clip, const Skeleton& source, const Skeleton& target, const JointMap& map,
                  RetargetReport* report = nullptr);

// True when the two skeletons have the same joints: count, names and parents, in order.
bool sameJoints(const Skeleton& a, const Skeleton& b);

// `clip`, made for `source`, for `target`: the clip itself when the two have the same joints,
// otherwise retargeted by joint names (report->drivenJoints > 0 then says so).
ClipPtr clipOnto(const ClipPtr& clip, const Skeleton& source, const Skeleton& target, RetargetReport* report = nullptr);

}  // namespace marionette
