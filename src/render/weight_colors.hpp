// Colors for weight visualization: one RGB (0..1) per vertex for each ColorMode.
#pragma once

#include <vector>

#include "core/character.hpp"
#include "core/math.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

// Joint j's own hue among `jointCount`: hues spread around the color wheel so neighbours in
// index order differ strongly (golden-ratio steps), full saturation, bright.
Vec3 jointColor(int joint, int jointCount);
// 0 -> dark blue, 0.5 -> green/yellow, 1 -> red (a perceptually ordered "jet"-like ramp).
Vec3 heatColor(float t);
// Influence counts 1..maxCount mapped onto the heat ramp (1 = blue, maxCount = red).
Vec3 influenceCountColor(int count, int maxCount);

// One color per vertex of `c` for `mode` (heatJoint: the joint WeightHeat shows);
// Plain gives `plain` everywhere.
std::vector<Vec3> vertexColors(const Character& c, ColorMode mode, int heatJoint, const Vec3& plain);

}  // namespace marionette::render
