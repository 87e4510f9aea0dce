#include "core/skinning/skinning.hpp"

#include <cassert>

namespace marionette {

const char* skinningMethodName(SkinningMethod m) {
    switch (m) {
        case SkinningMethod::LinearBlend: return "lbs";
        case SkinningMethod::DualQuaternion: return "dqs";
    }
    return "?";
}

bool parseSkinningMethod(const std::string& name, SkinningMethod& out) {
    if (name == "lbs") out = SkinningMethod::LinearBlend;
    else if (name == "dqs") out = SkinningMethod::DualQuaternion;
    else return false;
    return true;
}

void skinningTransforms(const AffineList& jointToWorld, const AffineList& inverseBind, AffineList& out) {
    assert(jointToWorld.size() == inverseBind.size());
    out.resize(jointToWorld.size());
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = jointToWorld[j] * inverseBind[j];
}

void skinLinearBlendReference(const std::vector<Vec3>& bind, const SkinWeights& w, const AffineList& m,
                              std::vector<Vec3>& out) {
    assert(static_cast<int>(bind.size()) == w.vertexCount());
    out.resize(bind.size());
    for (int v = 0; v < w.vertexCount(); ++v) {
        Vec3 sum = Vec3::Zero();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) sum += w.weights[i] * (m[w.joints[i]] * bind[v]);
        out[v] = sum;
    }
}

}  // namespace marionette
