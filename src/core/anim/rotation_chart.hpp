// The rotation spline's tools: a unit quaternion's logarithm and exponential as rotation
// vectors (axis times angle, radians), and the inverse right Jacobian of that exponential.
//
// A spline segment from key q0 works in q0's chart, q(u) = q0 * Exp(v(u)): v is a point of
// R^3, so a cubic in v is as easy as a scalar one. Exp's right Jacobian J_r(v) turns the
// chart's velocity v' into the body angular velocity w = J_r(v) v', and its inverse turns a
// key's angular velocity back into chart coordinates. About one fixed axis, v, v' and w are
// parallel and J_r acts as the identity: the spline is then exactly the scalar one of the
// angle. Everything here is double: segments are built once, then evaluated in float.
#pragma once

#include <Eigen/Geometry>

namespace marionette {

using Vec3d = Eigen::Vector3d;
using Quatd = Eigen::Quaterniond;

// The rotation vector of q's shorter arc (|result| <= pi): q and -q give the same.
Vec3d rotationLog(const Quatd& q);
// The unit quaternion turning by |v| about v / |v| (with w >= 0 for |v| <= pi).
Quatd rotationExp(const Vec3d& v);
// J_r(v)^-1 * w: the chart velocity at v that moves with body angular velocity w.
Vec3d inverseRightJacobianTimes(const Vec3d& v, const Vec3d& w);
// J_r(v) * v': the body angular velocity of q0 * Exp(v) moving with chart velocity v'.
Vec3d rightJacobianTimes(const Vec3d& v, const Vec3d& velocity);

}  // namespace marionette
