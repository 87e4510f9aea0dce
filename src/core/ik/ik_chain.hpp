// Chains: the joints a solver turns for one effector, and the skeleton facts that finding
// them and updating forward kinematics after them need, with no allocation per solve.
#pragma once

#include <span>
#include <vector>

#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

// A skeleton's depth-first order with each subtree's extent in it: the subtree of joint j
// is order()[position(j) .. end(j)), so "is a below b" is two comparisons.
class SkeletonRanges {
public:
    SkeletonRanges() = default;
    explicit SkeletonRanges(const Skeleton& skeleton);

    // True when this was made from `skeleton` (the same object, with as many joints).
    bool isFor(const Skeleton& skeleton) const { return skeleton_ == &skeleton && size_ == skeleton.size(); }
    int position(int joint) const { return position_[joint]; }
    int end(int joint) const { return end_[joint]; }
    // `joint` is `ancestor` or lies below it.
    bool contains(int ancestor, int joint) const {
        return position_[ancestor] <= position_[joint] && position_[joint] < end_[ancestor];
    }

    // Recomputes `world` for `joint` and everything below it from `pose`; the rest of
    // `world` must already hold this pose's transforms. No allocation.
    void updateWorld(const Skeleton& skeleton, const Pose& pose, AffineList& world, int joint) const;

private:
    const Skeleton* skeleton_ = nullptr;
    int size_ = 0;
    std::vector<int> position_, end_;
};

// The joints that turn to bring `effector` to a target, top of the chain first and the
// effector's parent last: its ancestors, at most `chainLength` of them (0: no limit), up to
// the root or to the first pinned joint, which is included (it turns in place). With
// `keepPinsStill`, the chain also stops below any joint whose turn would carry a pinned
// joint elsewhere with it: what a solver that turns only the chain needs so that pins never
// move. `pinned` holds one flag per joint. Reuses `out`'s storage.
void findChain(const Skeleton& skeleton, const SkeletonRanges& ranges, int effector, int chainLength,
               std::span<const int> pins, std::span<const char> pinned, bool keepPinsStill, std::vector<int>& out);

}  // namespace marionette
