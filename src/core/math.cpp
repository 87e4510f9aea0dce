#include "core/math.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

Quat quatFromEulerXYZ(const Vec3& e) {
    return Quat(Eigen::AngleAxisf(e.z(), Vec3::UnitZ())) * Quat(Eigen::AngleAxisf(e.y(), Vec3::UnitY())) *
           Quat(Eigen::AngleAxisf(e.x(), Vec3::UnitX()));
}

Vec3 eulerXYZFromQuat(const Quat& q) {
    // For R = Rz*Ry*Rx: R(2,0) = -sin(y), R(2,1) = cos(y) sin(x), R(2,2) = cos(y) cos(x),
    // R(1,0) = cos(y) sin(z), R(0,0) = cos(y) cos(z).
    const Mat3 r = q.normalized().toRotationMatrix();
    const float sy = std::clamp(-r(2, 0), -1.0f, 1.0f);
    const float y = std::asin(sy);
    if (std::abs(sy) < 0.99999f) {
        return {std::atan2(r(2, 1), r(2, 2)), y, std::atan2(r(1, 0), r(0, 0))};
    }
    // Gimbal lock: x and z rotate about the same axis; put it all in x.
    const float x = std::atan2(-r(1, 2), r(1, 1));
    return {x, y, 0.0f};
}

Affine composeTRS(const Vec3& t, const Quat& r, const Vec3& s) {
    Affine a = Affine::Identity();
    a.translate(t);
    a.rotate(r);
    a.scale(s);
    return a;
}

}  // namespace marionette
