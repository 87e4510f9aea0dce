// The rotation exponential and logarithm, and the exponential's derivative.
#include "core/meshik/rotation_log.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

using namespace marionette::meshik;

namespace {
constexpr double kPi = 3.14159265358979323846;

Mat3d angleAxis(double angle, const Vec3d& axis) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}
}  // namespace

TEST(RotationLog, ExpIsTheRotationAboutTheVector) {
    const Vec3d axis = Vec3d(1, -2, 0.5).normalized();
    for (double angle : {0.0, 1e-9, 1e-4, 0.3, 2.0, kPi - 1e-6, kPi, 4.0}) {
        EXPECT_LT((rotationExp(angle * axis) - angleAxis(angle, axis)).norm(), 1e-14) << angle;
    }
}

TEST(RotationLog, LogInvertsExpUpToPi) {
    const Vec3d axis = Vec3d(0.3, 0.4, -0.8).normalized();
    for (double angle : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 1.5, 3.0, kPi - 1e-9}) {
        const Vec3d w = angle * axis;
        EXPECT_LT((rotationLog(rotationExp(w)) - w).norm(), 1e-12) << angle;
    }
}

TEST(RotationLog, LogAtPiAndBeyondIsAPrincipalLogarithm) {
    const Vec3d axis = Vec3d(1, 1, 0).normalized();
    const Mat3d half = angleAxis(kPi, axis);
    const Vec3d w = rotationLog(half);
    EXPECT_NEAR(w.norm(), kPi, 1e-12);
    EXPECT_LT((rotationExp(w) - half).norm(), 1e-12);
    // 4 rad about the axis is 2 pi - 4 about the opposite one.
    const Vec3d beyond = rotationLog(angleAxis(4.0, axis));
    EXPECT_LT((beyond - (4.0 - 2 * kPi) * axis).norm(), 1e-12);
}

TEST(RotationLog, LeftJacobianIsTheDerivativeOfExp) {
    const Vec3d directions[] = {Vec3d(1, 0, 0), Vec3d(0.2, -0.7, 0.4), Vec3d(0, 0, 1)};
    for (const Vec3d& w : {Vec3d(0, 0, 0), Vec3d(1e-5, 0, 2e-5), Vec3d(0.3, -0.2, 0.9), Vec3d(2.0, 1.5, -1.0)}) {
        const Mat3d J = rotationExpLeftJacobian(w);
        for (const Vec3d& d : directions) {
            const double h = 1e-6;
            const Mat3d numeric = (rotationExp(w + h * d) - rotationExp(w - h * d)) / (2 * h);
            const Mat3d analytic = crossMatrix(J * d) * rotationExp(w);
            EXPECT_LT((numeric - analytic).norm(), 1e-8) << w.transpose() << " / " << d.transpose();
        }
    }
}

TEST(RotationLog, CrossMatrixIsTheCrossProduct) {
    const Vec3d a(1, 2, 3), b(-0.5, 4, 0.25);
    EXPECT_LT((crossMatrix(a) * b - a.cross(b)).norm(), 1e-15);
}
