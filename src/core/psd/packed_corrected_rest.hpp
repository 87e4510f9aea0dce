// A corrected rest mesh in the PackedSkin layout (what SkinningInputs::packedRestPositions
// takes), kept by its owner between frames: PoseSpaceDeformer::correctedRestPacked fills it
// once for a deformer and method and then rewrites only the blocks its examples move.
// A header of its own so that Instance can hold one without the deformer's includes.
#pragma once

#include <cstdint>
#include <vector>

namespace marionette {

struct SkinningMethod;

struct PackedCorrectedRest {
    std::vector<float> positions;
    std::uint64_t filledFor = 0;  // the deformer's serial() (0: not filled yet)
    const SkinningMethod* method = nullptr;
};

}  // namespace marionette
