#include "core/anim/rotation_chart.hpp"

#include <cmath>

namespace marionette {

Vec3d rotationLog(const Quatd& q) {
    // The shorter arc: w >= 0 (q and -q are one rotation).
    const double sign = q.w() < 0 ? -1.0 : 1.0;
    const Vec3d xyz = sign * q.vec();
    const double w = sign * q.w();
    const double s = xyz.norm();
    if (s < 1e-12) return 2.0 * xyz / std::max(w, 1e-300);  // angle ~ 2 s / w
    const double angle = 2.0 * std::atan2(s, w);
    return xyz * (angle / s);
}

Quatd rotationExp(const Vec3d& v) {
    const double angle = v.norm();
    const double half = 0.5 * angle;
    // sin(angle/2)/angle, with its series where the division loses digits.
    const double k = angle < 1e-6 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
    return Quatd(std::cos(half), k * v.x(), k * v.y(), k * v.z());
}

Vec3d inverseRightJacobianTimes(const Vec3d& v, const Vec3d& w) {
    // J_r^-1(v) = I + 1/2 [v]x + (1/a^2 - (1 + cos a) / (2 a sin a)) [v]x^2,  a = |v|
    // (1 + cos a) / sin a = cot(a/2), which stays finite up to a = pi.
    const double a = v.norm();
    const double c = a < 1e-4 ? 1.0 / 12.0 + a * a / 720.0
                              : 1.0 / (a * a) - std::cos(0.5 * a) / (2.0 * a * std::sin(0.5 * a));
    const Vec3d vw = v.cross(w);
    return w + 0.5 * vw + c * v.cross(vw);
}

Vec3d rightJacobianTimes(const Vec3d& v, const Vec3d& velocity) {
    // J_r(v) = I - (1 - cos a) / a^2 [v]x + (a - sin a) / a^3 [v]x^2
    const double a = v.norm();
    const double b = a < 1e-4 ? 0.5 - a * a / 24.0 : (1.0 - std::cos(a)) / (a * a);
    const double c = a < 1e-4 ? 1.0 / 6.0 - a * a / 120.0 : (a - std::sin(a)) / (a * a * a);
    const Vec3d vx = v.cross(velocity);
    return velocity - b * vx + c * v.cross(vx);
}

}  // namespace marionette
