#include "double_reference.hpp"

namespace marionette::reference {

namespace {

using Vec3d = Eigen::Vector3d;
using Quatd = Eigen::Quaterniond;

Vec3d unitOrZero(const Vec3d& v) {
    const double len = v.norm();
    return len > 0.0 ? Vec3d(v / len) : Vec3d::Zero();
}

struct DualQuatd {
    Quatd real, dual;
};

DualQuatd toDualQuat(const Affine& mf) {
    Eigen::Matrix3d r = mf.linear().cast<double>();
    for (int c = 0; c < 3; ++c) r.col(c).normalize();
    DualQuatd dq;
    dq.real = Quatd(r).normalized();
    const Vec3d t = mf.translation().cast<double>();
    dq.dual.coeffs() = 0.5 * (Quatd(0.0, t.x(), t.y(), t.z()) * dq.real).coeffs();
    return dq;
}

}  // namespace

ReferenceResult linearBlendDouble(const std::vector<Vec3>& p, const std::vector<Vec3>& n, const SkinWeights& w,
                                  const AffineList& m) {
    ReferenceResult out;
    for (int v = 0; v < w.vertexCount(); ++v) {
        Vec3d pos = Vec3d::Zero(), nor = Vec3d::Zero();
        const Vec3d bindNormal = n.empty() ? Vec3d::Zero() : unitOrZero(n[v].cast<double>());
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
            const Eigen::Affine3d mj = m[w.joints[i]].cast<double>();
            pos += double(w.weights[i]) * (mj * p[v].cast<double>());
            nor += double(w.weights[i]) * (mj.linear() * bindNormal);
        }
        out.positions.push_back(pos);
        out.normals.push_back(unitOrZero(nor));
        out.blendedNormalLength.push_back(nor.norm());
    }
    return out;
}

ReferenceResult dualQuaternionDouble(const std::vector<Vec3>& p, const std::vector<Vec3>& n, const SkinWeights& w,
                                     const AffineList& m) {
    std::vector<DualQuatd> dq;
    for (const Affine& a : m) dq.push_back(toDualQuat(a));
    ReferenceResult out;
    for (int v = 0; v < w.vertexCount(); ++v) {
        auto pivot = w.offsets[v];
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
            if (w.weights[i] > w.weights[pivot]) pivot = i;  // joints ascend: ties keep the lowest
        Eigen::Vector4d real = Eigen::Vector4d::Zero(), dual = Eigen::Vector4d::Zero();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
            const DualQuatd& q = dq[w.joints[i]];
            const double sign = q.real.coeffs().dot(dq[w.joints[pivot]].real.coeffs()) < 0.0 ? -1.0 : 1.0;
            real += sign * w.weights[i] * q.real.coeffs();
            dual += sign * w.weights[i] * q.dual.coeffs();
        }
        const double len = real.norm();
        Quatd r, d;
        r.coeffs() = real / len;
        d.coeffs() = dual / len;
        const Vec3d t = 2.0 * (d * r.conjugate()).vec();
        out.positions.push_back(r * p[v].cast<double>() + t);
        const Vec3d bindNormal = n.empty() ? Vec3d::Zero() : unitOrZero(n[v].cast<double>());
        out.normals.push_back(r * bindNormal);
        out.blendedNormalLength.push_back(1.0);
    }
    return out;
}

}  // namespace marionette::reference
