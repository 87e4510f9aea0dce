#include "core/math.hpp"
#include "random_draws.hpp"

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
        const float x = angle(rng), y = pitch(rng), z = angle(rng);  // in this order (see random_draws.hpp)
        const Vec3 e(x, y, z);
        const Vec3 back = eulerXYZFromQuat(quatFromEulerXYZ(e));
        EXPECT_TRUE(back.isApprox(e, 1e-3f)) << e.transpose() << " -> " << back.transpose();
    }
}

TEST(Math, EulerGimbalLockStillReproducesRotation) {
    const Vec3 e(0.4f, 1.5707963f, 0.2f);
    const Quat q = quatFromEulerXYZ(e);
    EXPECT_TRUE(quatFromEulerXYZ(eulerXYZFromQuat(q)).toRotationMatrix().isApprox(q.toRotationMatrix(), 1e-4f));
}

TEST(Math, EulerNearGivesBackTheTripleThatWasSet) {
    // Any triple the sliders can set (each in [-pi, pi], y past pi/2 too) comes back from
    // its own rotation when it is the hint: a slider never jumps while dragged.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> angle(-3.14f, 3.14f);
    for (int i = 0; i < 5000; ++i) {
        Vec3 e = drawVec3(angle, rng);
        if (i % 10 == 0) e.y() = (i % 20 ? 1.0f : -1.0f) * (1.5707964f + 0.01f * angle(rng));  // near the gimbal
        const Vec3 back = eulerXYZNear(quatFromEulerXYZ(e), e);
        const Mat3 want = quatFromEulerXYZ(e).toRotationMatrix();
        EXPECT_TRUE(quatFromEulerXYZ(back).toRotationMatrix().isApprox(want, 1e-4f)) << e.transpose();
        EXPECT_NEAR(back.y(), e.y(), 1e-3f) << e.transpose() << " -> " << back.transpose();
        // Near the gimbal floats fix only x - z (or x + z); away from it, each angle.
        if (std::abs(std::cos(e.y())) > 1e-2f) {
            EXPECT_TRUE(back.isApprox(e, 1e-3f)) << e.transpose() << " -> " << back.transpose();
        }
    }
}

TEST(Math, EulerNearFollowsADragPastTheGimbal) {
    // Dragging y from 0 to 3 in small steps, each view hinted by the last one, moves only y.
    Vec3 shown(0.3f, 0.0f, -0.2f);
    for (float y = 0.0f; y <= 3.0f; y += 0.01f) {
        const Vec3 set(0.3f, y, -0.2f);
        shown = eulerXYZNear(quatFromEulerXYZ(set), shown);
        ASSERT_TRUE(shown.isApprox(set, 2e-3f)) << y << ": " << shown.transpose();
    }
}

TEST(Math, EulerNearAtTheGimbalKeepsTheHintsZ) {
    const Vec3 e(0.7f, 1.5707964f, 0.4f);
    const Vec3 back = eulerXYZNear(quatFromEulerXYZ(e), e);
    EXPECT_NEAR(back.z(), 0.4f, 1e-6f);
    EXPECT_TRUE(quatFromEulerXYZ(back).toRotationMatrix().isApprox(quatFromEulerXYZ(e).toRotationMatrix(), 1e-4f));
}

TEST(Math, TransformNearlyEqualsTreatsQAndMinusQAlike) {
    Transform a;
    a.rotation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitX()));
    Transform b = a;
    b.rotation.coeffs() = -b.rotation.coeffs();
    EXPECT_TRUE(a.nearlyEquals(b));
    b.translation.x() = 1e-3f;
    EXPECT_FALSE(a.nearlyEquals(b));
}
