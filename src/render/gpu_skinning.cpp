#include "render/gpu_skinning.hpp"

#include <algorithm>
#include <cstring>

#include "core/skinning/dual_quaternion.hpp"

namespace marionette::render {

namespace {

// Linear blend: M_j's top three rows, one texel each.
void matrixRows(std::span<const Affine> m, std::vector<float>& out) {
    out.clear();
    out.reserve(m.size() * 12);
    for (const Affine& a : m)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) out.push_back(a.matrix()(r, c));
}

// Dual quaternions: the unit dual quaternion of M_j's rigid part, real then dual texel
// (x, y, z, w each), as the CPU kernels make it (dualQuatFromTransform drops scale).
void dualQuaternions(std::span<const Affine> m, std::vector<float>& out) {
    out.clear();
    out.reserve(m.size() * 8);
    for (const Affine& a : m) {
        const DualQuat dq = dualQuatFromTransform(a);
        for (float f : {dq.real.x(), dq.real.y(), dq.real.z(), dq.real.w(), dq.dual.x(), dq.dual.y(), dq.dual.z(),
                        dq.dual.w()})
            out.push_back(f);
    }
}

// Optimized centers of rotation: M_j's top three rows (for LBS of the center), then the
// unit quaternion of its rotation (x, y, z, w), as the CPU kernel's table has them.
void matrixRowsAndRotations(std::span<const Affine> m, std::vector<float>& out) {
    out.clear();
    out.reserve(m.size() * 16);
    for (const Affine& a : m) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) out.push_back(a.matrix()(r, c));
        const Quat q = dualQuatFromTransform(a).real;
        for (float f : {q.x(), q.y(), q.z(), q.w()}) out.push_back(f);
    }
}

const GpuSkinningVariant kVariants[] = {
    {"lbs", 1, 3, matrixRows},
    {"dqs", 2, 2, dualQuaternions},
    {"cor", 3, 4, matrixRowsAndRotations, true},
};

}  // namespace

std::span<const GpuSkinningVariant> gpuSkinningVariants() { return kVariants; }

const GpuSkinningVariant* findGpuSkinningVariant(const char* id) {
    if (!id) return nullptr;
    for (const GpuSkinningVariant& v : kVariants)
        if (std::strcmp(v.id, id) == 0) return &v;
    return nullptr;
}

int maxTexelsPerJoint() {
    int most = 1;
    for (const GpuSkinningVariant& v : kVariants) most = std::max(most, v.texelsPerJoint);
    return most;
}

}  // namespace marionette::render
