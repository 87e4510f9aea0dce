// Rotations as vectors: the matrix exponential and logarithm of SO(3), and the derivative
// of the exponential. Mesh IK blends rotations in this space (Sumner et al. 2005): the
// logarithm of a rotation is a vector w (axis times angle), weighted sums of such vectors
// are taken, and the exponential turns the sum back into a rotation.
#pragma once

#include <Eigen/Core>

namespace marionette::meshik {

using Vec3d = Eigen::Vector3d;
using Mat3d = Eigen::Matrix3d;

// [w]x, the cross-product matrix: [w]x v = w x v.
Mat3d crossMatrix(const Vec3d& w);

// exp([w]x): the rotation by |w| radians about w (Rodrigues' formula; exact at w = 0).
Mat3d rotationExp(const Vec3d& w);

// The principal logarithm: the w with |w| in [0, pi] and rotationExp(w) = R. R must be a
// rotation (orthonormal, determinant +1) up to rounding. At an angle of pi the axis sign is
// the one Eigen's quaternion gives: either is a logarithm.
Vec3d rotationLog(const Mat3d& R);

// The left Jacobian of SO(3): exp(w + d) = exp([J(w) d]x) exp(w) to first order in d, so the
// derivative of rotationExp(w) in the direction d is [J(w) d]x rotationExp(w).
Mat3d rotationExpLeftJacobian(const Vec3d& w);

}  // namespace marionette::meshik
