#include "core/anim/track_segment.hpp"

#include <cmath>

#include "core/anim/rotation_chart.hpp"
#include "core/anim/spline_tangent.hpp"

namespace marionette {

namespace {

using Vec4d = Eigen::Vector4d;

Quatd toDouble(const Quat& q) { return q.cast<double>().normalized(); }

// Hermite from p0 to p1 with end derivatives (in u) d0, d1, as power-basis coefficients.
template <class V>
void hermite(const V& p0, const V& p1, const V& d0, const V& d1, V& c3, V& c2, V& c1, V& c0) {
    c3 = 2.0 * p0 - 2.0 * p1 + d0 + d1;
    c2 = -3.0 * p0 + 3.0 * p1 - 2.0 * d0 - d1;
    c1 = d0;
    c0 = p0;
}

// dp/dt at key k: Catmull-Rom on non-uniform knots, one-sided at the ends.
Vec3d vec3Tangent(const Keyframes<Vec3>& keys, int k) {
    const int n = keys.size();
    if (n < 2) return Vec3d::Zero();
    const int a = k == 0 ? 0 : k - 1, b = k == n - 1 ? n - 1 : k + 1;
    return (keys.values[b] - keys.values[a]).cast<double>() / (double(keys.times[b]) - double(keys.times[a]));
}

// The body angular velocity at key k, in key k's own frame, by the same rule.
Vec3d angularVelocity(const Keyframes<Quat>& keys, int k) {
    const int n = keys.size();
    if (n < 2) return Vec3d::Zero();
    const Quatd qk = toDouble(keys.values[k]);
    const auto chart = [&](int j) { return rotationLog(qk.conjugate() * toDouble(keys.values[j])); };
    const int a = k == 0 ? 0 : k - 1, b = k == n - 1 ? n - 1 : k + 1;
    const Vec3d after = b == k ? Vec3d::Zero() : chart(b);
    const Vec3d before = a == k ? Vec3d::Zero() : chart(a);
    return (after - before) / (double(keys.times[b]) - double(keys.times[a]));
}

Vec4d coefficients(const Quat& q) { return q.cast<double>().coeffs(); }

}  // namespace

Vec3 splineTangent(const Keyframes<Vec3>& keys, int k) { return vec3Tangent(keys, k).cast<float>(); }

Vec3Segment makeSegment(const Keyframes<Vec3>& keys, int i) {
    Vec3Segment s;
    s.start = keys.times[i];
    s.c0 = keys.values[i];
    if (i + 1 >= keys.size()) return s;  // the last key: hold
    const double length = double(keys.times[i + 1]) - double(keys.times[i]);
    s.invLength = static_cast<float>(1.0 / length);
    const Vec3d p0 = keys.values[i].cast<double>(), p1 = keys.values[i + 1].cast<double>();
    Vec3d d0, d1;
    switch (interpolationOf(keys, i)) {
    case Interpolation::Step: return s;
    case Interpolation::Linear: s.c1 = (p1 - p0).cast<float>(); return s;
    case Interpolation::Spline:
        d0 = length * vec3Tangent(keys, i);
        d1 = length * vec3Tangent(keys, i + 1);
        break;
    case Interpolation::Cubic:
        d0 = length * keys.outTangents[i].cast<double>();
        d1 = length * keys.inTangents[i + 1].cast<double>();
        break;
    }
    Vec3d c3, c2, c1, c0;
    hermite(p0, p1, d0, d1, c3, c2, c1, c0);
    s.c3 = c3.cast<float>(), s.c2 = c2.cast<float>(), s.c1 = c1.cast<float>();
    return s;
}

QuatSegment makeSegment(const Keyframes<Quat>& keys, int i) {
    QuatSegment s;
    s.start = keys.times[i];
    s.key = keys.values[i].normalized();
    if (i + 1 >= keys.size()) return s;
    const double length = double(keys.times[i + 1]) - double(keys.times[i]);
    s.invLength = static_cast<float>(1.0 / length);
    const Interpolation how = interpolationOf(keys, i);
    if (how == Interpolation::Step) return s;
    if (how == Interpolation::Cubic) {
        s.componentwise = true;
        Vec4d c3, c2, c1, c0;
        hermite(coefficients(keys.values[i]), coefficients(keys.values[i + 1]),
                Vec4d(length * coefficients(keys.outTangents[i])), Vec4d(length * coefficients(keys.inTangents[i + 1])),
                c3, c2, c1, c0);
        s.c3 = c3.cast<float>(), s.c2 = c2.cast<float>(), s.c1 = c1.cast<float>(), s.c0 = c0.cast<float>();
        return s;
    }
    const Quatd q0 = toDouble(keys.values[i]);
    const Vec3d end = rotationLog(q0.conjugate() * toDouble(keys.values[i + 1]));
    if (how == Interpolation::Linear) {
        s.c1.head<3>() = end.cast<float>();
        return s;
    }
    const Vec3d d0 = length * angularVelocity(keys, i);
    const Vec3d d1 = length * inverseRightJacobianTimes(end, angularVelocity(keys, i + 1));
    Vec3d c3, c2, c1, c0;
    hermite(Vec3d(Vec3d::Zero()), end, d0, d1, c3, c2, c1, c0);
    s.c3.head<3>() = c3.cast<float>(), s.c2.head<3>() = c2.cast<float>(), s.c1.head<3>() = c1.cast<float>();
    return s;
}

Quat QuatSegment::at(float time) const {
    const float u = segmentParameter(start, invLength, time);
    const Vec4 p = ((c3 * u + c2) * u + c1) * u + c0;
    if (componentwise) {
        Quat q;
        q.coeffs() = p;
        return q.normalized();
    }
    const Vec3 v = p.head<3>();
    const float angle = v.norm();
    if (angle == 0.0f) return key;
    const float k = std::sin(0.5f * angle) / angle;
    const Quat step(std::cos(0.5f * angle), k * v.x(), k * v.y(), k * v.z());
    return (key * step).normalized();
}

}  // namespace marionette
