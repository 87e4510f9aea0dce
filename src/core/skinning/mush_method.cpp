// Delta mush (Mancewicz et al. 2014): LBS, smoothed, with the rest mesh's details added
// back in the smoothed surface's frames. Smooth, artist-friendly bends and twists, no
// candy-wrapper kinks; CPU only (delta_mush.hpp).
#include "core/skinning/folded_delta_mush.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/skinning_method.hpp"

#include <stdexcept>
#include <string>

namespace marionette {

namespace {

void skinDeltaMush(const SkinningInputs& in, const SkinningOutputs& out, const SkinOptions& options) {
    // The smoothing passes are folded into the weights (folded_delta_mush.hpp): one blend
    // of the joints' matrices, then the frames.
    const auto mush = foldedDeltaMush(in.character);
    // Corrected rest positions (pose-space deformation) ride along as offsets in the frames.
    thread_local std::vector<Vec3> offsetBuffer;
    std::span<const Vec3> offsets;
    const auto& rest = in.character.mesh.positions;
    if (!in.packedRestPositions.empty()) {
        packedSkin(in.character)->unpackPositions(in.packedRestPositions, offsetBuffer);
        for (std::size_t v = 0; v < rest.size(); ++v) offsetBuffer[v] -= rest[v];
        offsets = offsetBuffer;
    } else if (!in.restPositions.empty() && in.restPositions.data() != rest.data()) {
        if (in.restPositions.size() != rest.size())
            throw std::invalid_argument("skin: " + std::to_string(in.restPositions.size()) + " rest positions for " +
                                        std::to_string(rest.size()) + " vertices");
        offsetBuffer.resize(rest.size());
        for (std::size_t v = 0; v < rest.size(); ++v) offsetBuffer[v] = in.restPositions[v] - rest[v];
        offsets = offsetBuffer;
    }
    mush->apply(in.skinTransforms, out.positions, out.normals, offsets, options);
}

}  // namespace

extern const SkinningMethod kDeltaMushSkinning;
const SkinningMethod kDeltaMushSkinning{
    "mush",
    "Delta mush",
    "Mush",
    "delta mush (Mancewicz et al. 2014): smooth the LBS result, add the rest mesh's details back in its frames",
    nullptr,
    [](const Character& c) {
        foldedDeltaMush(c);
    },
    skinDeltaMush,
};

}  // namespace marionette
