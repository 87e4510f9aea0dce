#include "core/ik/rotation_math.hpp"

#include <cmath>

namespace marionette::ik {

Quatd shortestArc(const Vec3d& from, const Vec3d& to) {
    const double lengths = std::sqrt(from.squaredNorm() * to.squaredNorm());
    if (lengths < 1e-300) return Quatd::Identity();
    const double cosine = from.dot(to) / lengths;
    if (cosine < -1.0 + 1e-12) {
        const Vec3d axis = anyPerpendicular(from);
        return Quatd(0.0, axis.x(), axis.y(), axis.z());
    }
    // q = (1 + cos, sin * axis), normalized: the half-angle quaternion without trigonometry.
    const Vec3d cross = from.cross(to) / lengths;
    Quatd q(1.0 + cosine, cross.x(), cross.y(), cross.z());
    q.normalize();
    return q;
}

Quatd rotationFromVector(const Vec3d& v) {
    const double angle = v.norm();
    if (angle < 1e-12) {
        Quatd q(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z());
        return q.normalized();
    }
    const double s = std::sin(0.5 * angle) / angle;
    return Quatd(std::cos(0.5 * angle), s * v.x(), s * v.y(), s * v.z());
}

Vec3d rotationVector(const Quatd& q0) {
    const Quatd q = q0.w() < 0 ? Quatd(-q0.w(), -q0.x(), -q0.y(), -q0.z()) : q0;
    const double s = q.vec().norm();
    if (s < 1e-12) return 2.0 * q.vec();
    return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

Quatd rotationOf(const Mat3d& linear) {
    Mat3d r = linear;
    for (int c = 0; c < 3; ++c) {
        const double n = r.col(c).norm();
        if (n > 0) r.col(c) /= n;
    }
    return Quatd(r).normalized();
}

Vec3d anyPerpendicular(const Vec3d& v) {
    const Vec3d a = v.cwiseAbs();
    // Cross with the world axis least aligned with v.
    const Vec3d axis = a.x() <= a.y() && a.x() <= a.z() ? Vec3d::UnitX() : (a.y() <= a.z() ? Vec3d::UnitY() : Vec3d::UnitZ());
    return v.cross(axis).normalized();
}

}  // namespace marionette::ik
