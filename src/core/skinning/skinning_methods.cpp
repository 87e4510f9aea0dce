// The table of skinning methods. A new method: one file with its SkinningMethod entry,
// and one line here.
#include "core/skinning/skinning_method.hpp"

namespace marionette {

extern const SkinningMethod kLinearBlendSkinning;     // linear_blend_method.cpp
extern const SkinningMethod kDualQuaternionSkinning;  // dual_quaternion_method.cpp
extern const SkinningMethod kCenterOfRotationSkinning;  // cor_method.cpp
extern const SkinningMethod kDeltaMushSkinning;  // mush_method.cpp

namespace {
const SkinningMethod* const kMethods[] = {
    &kLinearBlendSkinning,
    &kDualQuaternionSkinning,
    &kCenterOfRotationSkinning,
    &kDeltaMushSkinning,
};
}  // namespace

std::span<const SkinningMethod* const> skinningMethods() { return kMethods; }

const SkinningMethod& defaultSkinningMethod() { return *kMethods[0]; }

const SkinningMethod* findSkinningMethod(std::string_view id) {
    for (const SkinningMethod* m : kMethods)
        if (id == m->id) return m;
    return nullptr;
}

std::vector<std::string> skinningMethodIds() {
    std::vector<std::string> ids;
    for (const SkinningMethod* m : kMethods) ids.emplace_back(m->id);
    return ids;
}

void skinCharacter(const SkinningMethod& method, const Character& character, std::span<const Affine> skinTransforms,
                   std::vector<Vec3>& positions, std::vector<Vec3>* normals, const SkinOptions& options) {
    positions.resize(character.mesh.positions.size());
    if (normals) normals->resize(positions.size());
    method.skin({character, skinTransforms, {}}, {positions, normals ? std::span<Vec3>(*normals) : std::span<Vec3>()},
                options);
}

}  // namespace marionette
