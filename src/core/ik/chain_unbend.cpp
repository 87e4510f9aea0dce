#include "core/ik/chain_unbend.hpp"

#include <algorithm>
#include <cmath>

#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

namespace {

// The angle at `at` between the directions to `a` and `b`; pi when the three are in line
// with `at` between (no bend).
double angleAt(const Vec3d& at, const Vec3d& a, const Vec3d& b) {
    const Vec3d u = a - at, v = b - at;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

double ChainUnbender::open(ChainPose& chain, double wanted, const JointLimits* limits) {
    const int n = chain.size();
    const Vec3d top = chain.position(0);
    double now = (chain.effector() - top).norm();
    if (n < 2 || now >= wanted) return now;
    order_.resize(n - 1);
    bend_.resize(n);
    for (int k = 1; k < n; ++k) {
        order_[k - 1] = k;
        bend_[k] = 3.14159265358979323846 - angleAt(chain.position(k), top, chain.effector());
    }
    std::sort(order_.begin(), order_.end(), [&](int a, int b) { return bend_[a] > bend_[b]; });
    for (const int k : order_) {
        const Vec3d& p = chain.position(k);
        const Vec3d u = top - p, v = chain.effector() - p;
        const double a = u.norm(), b = v.norm();
        if (a <= 0 || b <= 0) continue;
        // The angle at joint k that puts the effector `wanted` from the top (law of cosines),
        // or the straight line when that is beyond what this joint can do.
        const double cosWanted = std::clamp((a * a + b * b - wanted * wanted) / (2 * a * b), -1.0, 1.0);
        const double angle = std::acos(cosWanted), current = angleAt(p, top, chain.effector());
        if (angle <= current) continue;
        // Turning v about u x v by a positive angle moves it away from u: the bend opens.
        Vec3d axis = u.cross(v);
        if (axis.norm() <= 1e-12 * a * b) axis = anyPerpendicular(u);
        const Quatd delta(Eigen::AngleAxisd(angle - current, axis.normalized()));
        chain.turn(k, delta, limits);
        chain.forward(k);
        now = (chain.effector() - top).norm();
        if (now >= wanted * (1 - 1e-12)) break;
    }
    return now;
}

double aimTop(ChainPose& chain, const Vec3d& target, const JointLimits* limits) {
    if (chain.size() == 0) return (chain.effector() - target).norm();
    const Vec3d& top = chain.position(0);
    chain.turn(0, shortestArc(chain.effector() - top, target - top), limits);
    chain.forward(0);
    return (chain.effector() - target).norm();
}

}  // namespace marionette::ik
