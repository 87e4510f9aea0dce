#include "core/meshik/rotation_log.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace marionette::meshik {

namespace {
// The three functions of the angle that Rodrigues' formula and its Jacobian use, with
// their Taylor series near 0 where the closed forms lose every digit:
//   a = sin t / t,  b = (1 - cos t) / t^2,  c = (t - sin t) / t^3.
struct AngleTerms {
    double a, b, c;
};
AngleTerms angleTerms(double t2) {
    if (t2 < 1e-6) {  // t < 1e-3: the next terms are below 1e-19
        return {1.0 - t2 / 6.0 + t2 * t2 / 120.0, 0.5 - t2 / 24.0 + t2 * t2 / 720.0,
                1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0};
    }
    const double t = std::sqrt(t2), s = std::sin(t), co = std::cos(t);
    return {s / t, (1.0 - co) / t2, (t - s) / (t2 * t)};
}
}  // namespace

Mat3d crossMatrix(const Vec3d& w) {
    Mat3d m;
    m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    return m;
}

Mat3d rotationExp(const Vec3d& w) {
    const AngleTerms k = angleTerms(w.squaredNorm());
    const Mat3d W = crossMatrix(w);
    return Mat3d::Identity() + k.a * W + k.b * (W * W);
}

Vec3d rotationLog(const Mat3d& R) {
    Eigen::Quaterniond q(R);
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // the angle in [0, pi]
    const Vec3d v = q.vec();
    const double s = v.norm();
    // q = (cos t/2, sin t/2 axis): t = 2 atan2(|v|, w), well conditioned at every angle.
    if (s < 1e-12) return 2.0 * v;  // 2 sin(t/2) = t to within t^3/24
    return v * (2.0 * std::atan2(s, q.w()) / s);
}

Mat3d rotationExpLeftJacobian(const Vec3d& w) {
    const AngleTerms k = angleTerms(w.squaredNorm());
    const Mat3d W = crossMatrix(w);
    return Mat3d::Identity() + k.b * W + k.c * (W * W);
}

}  // namespace marionette::meshik
