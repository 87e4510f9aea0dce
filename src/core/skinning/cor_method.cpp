// Optimized centers of rotation (Le and Hodgins 2016): each vertex turns by the blended
// quaternion of its joints about a center precomputed from the weights' similarity over
// the surface, which LBS moves. No candy wrapper at twists, no bulge at bends, at near-LBS
// cost; vertices without a center fall back to LBS (cor_centers.hpp, counted in `info`).
#include "core/skinning/blend_skinning.hpp"
#include "core/skinning/cor_centers.hpp"

namespace marionette {

extern const SkinningMethod kCenterOfRotationSkinning;
const SkinningMethod kCenterOfRotationSkinning{
    "cor",
    "Optimized centers of rotation (CoR)",
    "CoR",
    "optimized centers of rotation (Le and Hodgins 2016): quaternion rotation about a center LBS moves",
    "cor",
    [](const Character& c) { corData(c); },
    [](const SkinningInputs& in, const SkinningOutputs& out, const SkinOptions& options) {
        const auto data = corData(in.character);
        skinWithBlend(BlendKind::CenterOfRotation, in, out, options, data->packedCenters, data->sharedJointPairs);
    },
};

}  // namespace marionette
