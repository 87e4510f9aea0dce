#include "core/ik/ik_chain.hpp"

#include <algorithm>

namespace marionette {

SkeletonRanges::SkeletonRanges(const Skeleton& skeleton) : skeleton_(&skeleton), size_(skeleton.size()) {
    const std::vector<int>& order = skeleton.topologicalOrder();
    position_.assign(size_, 0);
    end_.assign(size_, 0);
    for (int k = 0; k < size_; ++k) position_[order[k]] = k;
    // Depth first: a subtree ends where its last descendant does.
    for (int k = size_ - 1; k >= 0; --k) {
        const int j = order[k];
        int end = k + 1;
        for (int c : skeleton.children(j)) end = std::max(end, end_[c]);
        end_[j] = end;
    }
}

void SkeletonRanges::updateWorld(const Skeleton& skeleton, const Pose& pose, AffineList& world, int joint) const {
    const std::vector<int>& order = skeleton.topologicalOrder();
    for (int k = position_[joint]; k < end_[joint]; ++k) {
        const int j = order[k];
        const int parent = skeleton.joint(j).parent;
        world[j] = parent < 0 ? pose.localMatrix(j) : Affine(world[parent] * pose.localMatrix(j));
    }
}

void findChain(const Skeleton& skeleton, const SkeletonRanges& ranges, int effector, int chainLength,
               std::span<const int> pins, std::span<const char> pinned, bool keepPinsStill, std::vector<int>& out) {
    out.clear();
    for (int j = skeleton.joint(effector).parent; j >= 0; j = skeleton.joint(j).parent) {
        if (chainLength > 0 && static_cast<int>(out.size()) >= chainLength) break;
        if (keepPinsStill) {
            // Turning j moves everything below it; a pin there (other than j) would move.
            bool carriesPin = false;
            for (int p : pins) carriesPin = carriesPin || (p != j && ranges.contains(j, p));
            if (carriesPin) break;
        }
        out.push_back(j);
        if (pinned[j]) break;
    }
    std::reverse(out.begin(), out.end());
}

}  // namespace marionette
