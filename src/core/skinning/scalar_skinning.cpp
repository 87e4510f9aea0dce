#include "core/skinning/scalar_skinning.hpp"

namespace marionette {

void skinLinearBlendScalar(const std::vector<Vec3>& bind, const std::vector<Vec3>& bindNormals, const SkinWeights& w,
                           const AffineList& m, std::vector<Vec3>& positions, std::vector<Vec3>* normals) {
    const int n = w.vertexCount();
    const bool withNormals = normals && !bindNormals.empty();
    positions.resize(n);
    if (withNormals) normals->resize(n);
    for (int v = 0; v < n; ++v) {
        Vec3 p = Vec3::Zero(), q = Vec3::Zero();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
            const Affine& mj = m[w.joints[i]];
            p += w.weights[i] * (mj.linear() * bind[v] + mj.translation());
            if (withNormals) q += w.weights[i] * (mj.linear() * bindNormals[v]);
        }
        positions[v] = p;
        if (withNormals) {
            const float len = q.norm();
            (*normals)[v] = len > 0.0f ? Vec3(q / len) : Vec3::Zero();
        }
    }
}

}  // namespace marionette
