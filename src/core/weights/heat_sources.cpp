#include "core/weights/heat_sources.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

namespace {
// Bones this much farther than the nearest one still count as equally near: a vertex level
// with a joint is as near the bone that ends there as the one that starts there.
constexpr float kTieTolerance = 1e-3f;
}  // namespace

HeatSource heatSourceAt(const Vec3& p, std::uint32_t vertex, const std::vector<BoneSegment>& bones,
                        const OcclusionBvh* visibility, float heatConstant, float minDistance) {
    HeatSource source;
    struct Candidate {
        float distance;
        Vec3 closest;
        std::uint32_t bone;
    };
    std::vector<Candidate> candidates(bones.size());
    for (std::uint32_t b = 0; b < bones.size(); ++b) {
        Vec3 q;
        const float d2 = squaredDistanceToSegment(p, bones[b].a, bones[b].b, &q);
        candidates[b] = {std::sqrt(d2), q, b};
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
    float nearest = -1.0f;
    for (const Candidate& c : candidates) {
        if (nearest >= 0.0f && c.distance > nearest * (1.0f + kTieTolerance) + 1e-7f) break;
        if (visibility && visibility->segmentHits(p, c.closest, vertex)) continue;
        if (nearest < 0.0f) nearest = c.distance;
        source.bones.push_back(c.bone);
    }
    if (nearest >= 0.0f) {
        const float d = std::max(nearest, minDistance);
        source.heat = heatConstant / (d * d);
    }
    return source;
}

}  // namespace marionette
