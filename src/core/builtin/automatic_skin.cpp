#include "core/builtin/automatic_skin.hpp"

#include "core/weights/bone_heat.hpp"

namespace marionette {

void skinWithBoneHeat(Character& c, int maxInfluences) {
    BoneHeatOptions options;
    options.leafBoneFraction = 0.0f;
    options.maxInfluences = maxInfluences;
    c.weights = computeBoneHeatWeights(c.skeleton, c.mesh, options).weights;
}

}  // namespace marionette
