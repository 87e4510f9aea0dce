#include "core/skinning/blend_skinning.hpp"

#include <stdexcept>

namespace marionette {

void skinWithBlend(BlendKind blend, const SkinningInputs& in, const SkinningOutputs& out, const SkinOptions& options,
                   std::span<const float> centers, std::span<const std::int32_t> corSharedJointPairs) {
    const auto packed = packedSkin(in.character);
    if (!in.packedRestPositions.empty()) {  // already packed (skinPacked checks the size)
        skinPacked(*packed, blend, in.skinTransforms, out.positions, out.normals, options, in.packedRestPositions, centers, corSharedJointPairs);
        return;
    }
    if (in.restPositions.empty() || in.restPositions.data() == in.character.mesh.positions.data()) {
        skinPacked(*packed, blend, in.skinTransforms, out.positions, out.normals, options, {}, centers, corSharedJointPairs);
        return;
    }
    thread_local std::vector<float> rest;  // reused: no allocation per frame once warm
    packed->packPositions(in.restPositions, rest);
    skinPacked(*packed, blend, in.skinTransforms, out.positions, out.normals, options, rest, centers, corSharedJointPairs);
}

}  // namespace marionette
