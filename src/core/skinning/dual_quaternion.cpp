#include "core/skinning/dual_quaternion.hpp"

namespace marionette {

DualQuat dualQuatFromTransform(const Affine& m) {
    Mat3 r = m.linear();
    for (int c = 0; c < 3; ++c) {
        const float len = r.col(c).norm();
        if (len > 0.0f) r.col(c) /= len;
    }
    DualQuat dq;
    dq.real = Quat(r).normalized();
    const Vec3 t = m.translation();
    const Quat tq(0.0f, t.x(), t.y(), t.z());
    dq.dual.coeffs() = 0.5f * (tq * dq.real).coeffs();
    return dq;
}

Affine transformFromDualQuat(const DualQuat& dq) {
    const Quat t = dq.dual * dq.real.conjugate();
    Affine m = Affine::Identity();
    m.linear() = dq.real.toRotationMatrix();
    m.translation() = 2.0f * t.vec();
    return m;
}

}  // namespace marionette
