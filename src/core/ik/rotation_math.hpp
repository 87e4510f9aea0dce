// Double-precision rotation helpers the solvers share. The solvers work in double inside
// (a pinned joint must stay within 1e-5 of where it was after a hundred iterations) and
// hand back float rotations.
#pragma once

#include <Eigen/Geometry>

#include "core/math.hpp"

namespace marionette::ik {

using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;
using Quatd = Eigen::Quaterniond;

// The shortest rotation turning direction `from` into direction `to` (neither need be
// unit). Identity when either is (nearly) zero; a half turn about some perpendicular when
// they point apart. Cheaper than Eigen's FromTwoVectors, which runs an SVD in that case.
Quatd shortestArc(const Vec3d& from, const Vec3d& to);

// exp of a rotation vector (axis times angle, radians).
Quatd rotationFromVector(const Vec3d& v);
// log: the rotation vector of q, angle in [0, pi].
Vec3d rotationVector(const Quatd& q);

// The rotation part of a linear map: its columns normalized. Exact for rotation times a
// scale along the joint's own axes, which is what skeletons hold.
Quatd rotationOf(const Mat3d& linear);

// Any unit vector perpendicular to v (v nonzero); continuous in v away from the switch
// between the two axes it is made from.
Vec3d anyPerpendicular(const Vec3d& v);

inline Vec3d toDouble(const Vec3& v) { return v.cast<double>(); }
inline Quatd toDouble(const Quat& q) { return q.cast<double>(); }

}  // namespace marionette::ik
