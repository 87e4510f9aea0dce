#include "core/math.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace marionette;

TEST(Math, EulerConventionIsRzRyRx) {
    const Vec3 e(0.3f, -0.7f, 1.1f);
    const Mat3 expected = (Eigen::AngleAxisf(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisf(e.y(), Vec3::UnitY()) *
                           Eigen::AngleAxisf(e.x(), Vec3::UnitX()))
                              .toRotationMatrix();
    EXPECT_TRUE(quatFromEulerXYZ(e).toRotationMatrix().isApprox(expected, 1e-6f));
    // X is applied first: rotating the x axis by rx alone leaves it in place.
    EXPECT_TRUE((quatFromEulerXYZ(Vec3(1.0f, 0, 0)) * Vec3::UnitX()).isApprox(Vec3::UnitX()));
    // Rz(90deg) takes x to y.
    EXPECT_TRUE((quatFromEulerXYZ(Vec3(0, 0, 1.5707963f)) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-6f));
}

TEST(Math, EulerRoundTrip) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> angle(-3.1f, 3.1f), pitch(-1.5f, 1.5f);
    for (int i = 0; i < 1000; ++i) {
        const Vec3 e(angle(rng), pitch(rng), angle(rng));
        const Vec3 back = eulerXYZFromQuat(quatFromEulerXYZ(e));
        EXPECT_TRUE(back.isApprox(e, 1e-3f)) << e.transpose() << " -> " << back.transpose();
    }
}

TEST(Math, EulerGimbalLockStillReproducesRotation) {
    const Vec3 e(0.4f, 1.5707963f, 0.2f);
    const Quat q = quatFromEulerXYZ(e);
    EXPECT_TRUE(quatFromEulerXYZ(eulerXYZFromQuat(q)).toRotationMatrix().isApprox(q.toRotationMatrix(), 1e-4f));
}
