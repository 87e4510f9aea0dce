// The skinning interface: every method (linear blend, dual quaternions, ...) turns the
// bind-pose vertices, the weights and the per-joint skinning transforms M_j = T_j * B_j^-1
// into posed vertices. Methods are interchangeable so the viewer can switch and compare.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/skin_weights.hpp"

namespace marionette {

// The skinning methods a character can be deformed with; PosedCharacter::setSkinningMethod
// switches between them.
enum class SkinningMethod {
    LinearBlend,     // SSD / linear blend skinning: v' = sum_j w_j M_j v
    DualQuaternion,  // Kavan et al. 2007: blend rigid transforms as dual quaternions
};
const char* skinningMethodName(SkinningMethod m);  // "lbs", "dqs"
// Accepts "lbs" and "dqs"; false for anything else.
bool parseSkinningMethod(const std::string& name, SkinningMethod& out);

// M_j = T_j * B_j^-1 for every joint.
void skinningTransforms(const AffineList& jointToWorld, const AffineList& inverseBind, AffineList& out);

// The assignment's SSD, written as plainly as possible:
//     v' = sum_j w_j * T_j * B_j^-1 * v
// the reference every faster kernel is tested against.
void skinLinearBlendReference(const std::vector<Vec3>& bindPositions, const SkinWeights& weights,
                              const AffineList& skinTransforms, std::vector<Vec3>& out);

}  // namespace marionette
