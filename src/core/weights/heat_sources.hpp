// Where bone heat enters the surface: for each vertex, its nearest visible bone (or bones,
// when several are equally near), and the heat H = c / d^2 it receives from it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/weights/bone_segments.hpp"
#include "core/weights/occlusion_bvh.hpp"

namespace marionette {

struct HeatSource {
    float heat = 0.0f;                       // c / d^2; 0 when no bone is visible
    std::vector<std::uint32_t> bones;        // the nearest visible bones, sharing the heat equally
};

// visibility == nullptr: every bone counts as visible (the fallback for hidden pieces).
// `minDistance` keeps the heat finite for a vertex that lies on a bone.
HeatSource heatSourceAt(const Vec3& p, std::uint32_t vertex, const std::vector<BoneSegment>& bones,
                        const OcclusionBvh* visibility, float heatConstant, float minDistance);

}  // namespace marionette
