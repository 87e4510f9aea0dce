#include "core/ik/joint_limits.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

using ik::Quatd;
using ik::Vec3d;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

Quatd eulerQuat(const Vec3d& e) {
    return Quatd(Eigen::AngleAxisd(e.z(), Vec3d::UnitZ())) * Quatd(Eigen::AngleAxisd(e.y(), Vec3d::UnitY())) *
           Quatd(Eigen::AngleAxisd(e.x(), Vec3d::UnitX()));
}

// Below this cos(y), x and z turn about one axis (gimbal lock) as far as doubles can tell.
constexpr double kGimbal = 1e-7;

// One Euler triple of q (R = Rz*Ry*Rx), y in [-pi/2, pi/2]; in gimbal lock, all in x.
Vec3d eulerOf(const Quatd& q) {
    const ik::Mat3d r = q.toRotationMatrix();
    const double cy = std::hypot(r(2, 1), r(2, 2));
    const double y = std::atan2(-r(2, 0), cy);
    if (cy > kGimbal) return {std::atan2(r(2, 1), r(2, 2)), y, std::atan2(r(1, 0), r(0, 0))};
    return {std::atan2(-r(1, 2), r(1, 1)), y, 0.0};
}

// a moved by whole turns to the place nearest the interval [lo, hi].
double wrapTowards(double a, double lo, double hi) {
    const double mid = 0.5 * (lo + hi);
    return a + std::round((mid - a) / (2 * kPi)) * 2 * kPi;
}

double outside(double a, double lo, double hi) { return a < lo ? lo - a : (a > hi ? a - hi : 0.0); }

// The Euler triple of `relative` that the box [lo, hi] needs the least change of, and that
// change. A rotation has two triples, (x, y, z) and (x + pi, pi - y, z + pi); in gimbal
// lock (y = +-pi/2) a whole family, x -+ z fixed, of which the box's own corners and edges
// are tried.
Vec3d nearestTriple(const Quatd& relative, const Vec3d& lo, const Vec3d& hi, double& change) {
    const Vec3d first = eulerOf(relative);
    Vec3d candidates[2 + 3 * 7];
    int count = 0;
    candidates[count++] = first;
    candidates[count++] = Vec3d(first.x() + kPi, kPi - first.y(), first.z() + kPi);
    if (std::cos(first.y()) <= kGimbal) {
        // R depends on x - s z only (s = sin y = +-1): choose z, and x = c + s z.
        const double sign = first.y() > 0 ? 1.0 : -1.0;
        for (int turn = -1; turn <= 1; ++turn) {
            const double c = first.x() - sign * first.z() + 2 * kPi * turn;
            const double zs[7] = {lo.z(), hi.z(), std::clamp(0.0, lo.z(), hi.z()),
                                  std::clamp(sign * (lo.x() - c), lo.z(), hi.z()),
                                  std::clamp(sign * (hi.x() - c), lo.z(), hi.z()),
                                  std::clamp(sign * (0.5 * (lo.x() + hi.x()) - c), lo.z(), hi.z()),
                                  first.z()};
            for (double z : zs) candidates[count++] = Vec3d(c + sign * z, first.y(), z);
        }
    }
    Vec3d best = first;
    change = 1e300;
    for (int k = 0; k < count; ++k) {
        Vec3d w;
        double cost = 0;
        for (int i = 0; i < 3; ++i) {
            w[i] = wrapTowards(candidates[k][i], lo[i], hi[i]);
            const double o = outside(w[i], lo[i], hi[i]);
            cost += o * o;
        }
        if (cost < change) {
            change = cost;
            best = w;
        }
    }
    change = std::sqrt(change);
    return best;
}

// Twist of q about the unit axis a, and the swing that remains: q = swing * twist.
void splitSwingTwist(const Quatd& q, const Vec3d& a, Quatd& swing, double& twistAngle) {
    const double along = q.vec().dot(a);
    Quatd twist(q.w(), along * a.x(), along * a.y(), along * a.z());
    const double n = twist.norm();
    if (n < 1e-12) {
        twist = Quatd::Identity();  // a half-turn swing: no twist can be told apart
    } else {
        twist.coeffs() /= n;
    }
    if (twist.w() < 0) twist.coeffs() *= -1.0;
    twistAngle = 2.0 * std::atan2(twist.vec().dot(a), twist.w());
    swing = q * twist.conjugate();
}

}  // namespace

JointLimit JointLimit::euler(const Vec3& minDegrees, const Vec3& maxDegrees) {
    JointLimit l;
    l.kind = Kind::Euler;
    l.minDegrees = minDegrees;
    l.maxDegrees = maxDegrees;
    return l;
}

JointLimit JointLimit::swingTwist(float swingDegrees, float twistMinDegrees, float twistMaxDegrees) {
    JointLimit l;
    l.kind = Kind::SwingTwist;
    l.swingDegrees = swingDegrees;
    l.twistMinDegrees = twistMinDegrees;
    l.twistMaxDegrees = twistMaxDegrees;
    return l;
}

JointLimits::JointLimits(const Skeleton& skeleton) {
    const int n = skeleton.size();
    limits_.assign(n, JointLimit{});
    rest_.resize(n);
    twistAxis_.resize(n);
    for (int j = 0; j < n; ++j) {
        const Joint& joint = skeleton.joint(j);
        rest_[j] = ik::toDouble(joint.rest.rotation).normalized();
        // The bone that leaves the joint: towards its first child, else the one that ends
        // at it continued (its own rest translation seen from its rest frame).
        Vec3 axis = Vec3::Zero();
        for (int c : skeleton.children(j))
            if (skeleton.joint(c).rest.translation.norm() > 0) {
                axis = skeleton.joint(c).rest.translation;
                break;
            }
        if (axis.norm() == 0) axis = joint.rest.rotation.conjugate() * joint.rest.translation;
        twistAxis_[j] = axis.norm() > 0 ? Vec3(axis.normalized()) : Vec3::UnitY();
    }
}

bool JointLimits::empty() const { return limitedCount() == 0; }

int JointLimits::limitedCount() const {
    return static_cast<int>(std::count_if(limits_.begin(), limits_.end(), [](const JointLimit& l) { return l.limited(); }));
}

Quatd JointLimits::clamp(int joint, const Quatd& localRotation) const {
    const JointLimit& l = limits_[joint];
    if (!l.limited()) return localRotation;
    const Quatd relative = (rest_[joint].conjugate() * localRotation).normalized();
    Quatd limited;
    if (l.kind == JointLimit::Kind::Euler) {
        const Vec3d lo = l.minDegrees.cast<double>() * kDegree, hi = l.maxDegrees.cast<double>() * kDegree;
        double change = 0;
        Vec3d e = nearestTriple(relative, lo, hi, change);
        if (change == 0) return localRotation;
        for (int i = 0; i < 3; ++i) e[i] = std::clamp(e[i], lo[i], hi[i]);
        limited = eulerQuat(e);
    } else {
        const Vec3d axis = twistAxis_[joint].cast<double>();
        Quatd swing;
        double twist = 0;
        splitSwingTwist(relative, axis, swing, twist);
        const double twistLo = l.twistMinDegrees * kDegree, twistHi = l.twistMaxDegrees * kDegree;
        const double cone = l.swingDegrees * kDegree;
        Vec3d swingVector = ik::rotationVector(swing);
        const double swingAngle = swingVector.norm();
        const double clampedTwist = std::clamp(twist, twistLo, twistHi);
        if (swingAngle <= cone && clampedTwist == twist) return localRotation;
        if (swingAngle > cone) swingVector *= cone / swingAngle;
        limited = ik::rotationFromVector(swingVector) * Quatd(Eigen::AngleAxisd(clampedTwist, axis));
    }
    return (rest_[joint] * limited).normalized();
}

Quat JointLimits::clamp(int joint, const Quat& localRotation) const {
    if (!limits_[joint].limited()) return localRotation;
    return clamp(joint, ik::toDouble(localRotation)).cast<float>();
}

bool JointLimits::eulerRange(int joint, Vec3d& lo, Vec3d& hi) const {
    const JointLimit& l = limits_[joint];
    if (l.kind != JointLimit::Kind::Euler) return false;
    lo = l.minDegrees.cast<double>() * kDegree;
    hi = l.maxDegrees.cast<double>() * kDegree;
    return true;
}

Vec3d JointLimits::nearestEuler(int joint, const Quatd& localRotation) const {
    Vec3d lo, hi;
    if (!eulerRange(joint, lo, hi)) lo = hi = Vec3d::Zero();
    double change = 0;
    return nearestTriple((rest_[joint].conjugate() * localRotation).normalized(), lo, hi, change);
}

double JointLimits::excessDegrees(int joint, const Quat& localRotation) const {
    const JointLimit& l = limits_[joint];
    if (!l.limited()) return 0.0;
    const Quatd relative = (rest_[joint].conjugate() * ik::toDouble(localRotation)).normalized();
    if (l.kind == JointLimit::Kind::Euler) {
        double change = 0;
        nearestTriple(relative, l.minDegrees.cast<double>() * kDegree, l.maxDegrees.cast<double>() * kDegree, change);
        return change / kDegree;
    }
    Quatd swing;
    double twist = 0;
    splitSwingTwist(relative, twistAxis_[joint].cast<double>(), swing, twist);
    const double swingAngle = ik::rotationVector(swing).norm() / kDegree;
    const double t = twist / kDegree;
    return std::max(std::max(0.0, swingAngle - l.swingDegrees), outside(t, l.twistMinDegrees, l.twistMaxDegrees));
}

double JointLimits::twistRadians(int joint, const Quatd& localRotation) const {
    const Quatd relative = (rest_[joint].conjugate() * localRotation).normalized();
    Quatd swing;
    double twist = 0;
    splitSwingTwist(relative, twistAxis_[joint].cast<double>(), swing, twist);
    return twist;
}

}  // namespace marionette
