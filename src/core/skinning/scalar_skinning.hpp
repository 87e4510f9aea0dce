// The plain scalar LBS loop, positions and (optionally) normals, straight off the CSR
// weights: what `marionette bench` measures the fast kernels against. It computes what
// the lbs method (skinPacked with BlendKind::LinearBlend) computes, one vertex and one influence at a time.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/rig/skin_weights.hpp"

namespace marionette {

// bindNormals empty or normals == nullptr: positions only. Normals are transformed by each
// influence's linear part, blended, and renormalized.
void skinLinearBlendScalar(const std::vector<Vec3>& bindPositions, const std::vector<Vec3>& bindNormals,
                           const SkinWeights& weights, const AffineList& skinTransforms,
                           std::vector<Vec3>& positions, std::vector<Vec3>* normals);

}  // namespace marionette
