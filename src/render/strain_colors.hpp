// The strain color mode (`render --colors strain`): each vertex's edge-length strain in
// the pose, |l / l_rest - 1| averaged over its edges (core/metrics), as a heat map from 0
// to kStrainScale, the same scale for every method and pose so pictures compare.
#pragma once

#include <vector>

#include "render/color_modes.hpp"

namespace marionette::render {

inline constexpr float kStrainScale = 0.20f;  // red: 20% strain or more

void strainColors(const ColorInput& input, std::vector<Vec3>& out);
Legend strainLegend(const ColorInput& input);

}  // namespace marionette::render
