// Colors for weight visualization (the color modes of color_modes.hpp): joint hues, the
// heat ramp, influence counts, and per-vertex colors for any mode.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/rig/character.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

// Joint j's own color, from a palette built to stay distinct for color-blind viewers too
// (weight_colors.cpp); neighbours in index order differ most. It repeats every
// jointPaletteSize() joints.
Vec3 jointColor(int joint, int jointCount);
int jointPaletteSize();
// 0 -> dark blue, 0.5 -> green/yellow, 1 -> red (a perceptually ordered "jet"-like ramp).
Vec3 heatColor(float t);
// Influence counts 1..maxCount mapped onto the heat ramp (1 = blue, maxCount = red).
Vec3 influenceCountColor(int count, int maxCount);

// One color per vertex of `c` for `mode` at rest (heatJoint: the joint WeightHeat
// shows); Plain gives `plain` everywhere. Through the color mode table.
std::vector<Vec3> vertexColors(const Character& c, ColorMode mode, int heatJoint, const Vec3& plain);

}  // namespace marionette::render
