// The few math helpers Eigen lacks, and the project's rotation convention.
//
// Convention (README, DESIGN.md): Euler angles are radians and a joint's local rotation is
//     R = Rz(rz) * Ry(ry) * Rx(rx)       (X is applied first, Blender's "XYZ Euler")
// and its local transform is Translate(t) * R.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace marionette {

using Vec3 = Eigen::Vector3f;
using Vec4 = Eigen::Vector4f;
using Mat3 = Eigen::Matrix3f;
using Mat4 = Eigen::Matrix4f;
using Quat = Eigen::Quaternionf;
using Affine = Eigen::Affine3f;  // stored as a full 4x4 matrix
using AffineList = std::vector<Affine, Eigen::aligned_allocator<Affine>>;

// R = Rz(euler.z) * Ry(euler.y) * Rx(euler.x)
Quat quatFromEulerXYZ(const Vec3& euler);

// The inverse of quatFromEulerXYZ: angles in [-pi, pi], with y in [-pi/2, pi/2].
Vec3 eulerXYZFromQuat(const Quat& q);

// Translate(t) * Rotate(r) * Scale(s), the general rest transform of a joint.
Affine composeTRS(const Vec3& t, const Quat& r, const Vec3& s);

}  // namespace marionette
