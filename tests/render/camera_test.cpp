#include "render/camera.hpp"

#include <gtest/gtest.h>

namespace marionette::render {
namespace {

Vec3 toCamera(const OrbitCamera& c, const Vec3& p) { return (c.view() * p.homogeneous()).head<3>(); }

TEST(OrbitCamera, LooksAtTheTargetFromTheEye) {
    OrbitCamera c;
    c.target = Vec3(1, 2, 3);
    c.distance = 5;
    c.yaw = 0.7f;
    c.pitch = 0.4f;
    EXPECT_TRUE(toCamera(c, c.eye()).isZero(1e-5f));
    EXPECT_TRUE(toCamera(c, c.target).isApprox(Vec3(0, 0, -5), 1e-5f));
    EXPECT_NEAR((c.eye() - c.target).norm(), 5.0f, 1e-5f);
    EXPECT_GT(c.eye().y(), c.target.y());  // positive pitch looks down from above
    // World up stays up on screen.
    EXPECT_GT((c.view().topLeftCorner<3, 3>() * Vec3::UnitY()).y(), 0.0f);
}

TEST(OrbitCamera, YawZeroLooksAlongMinusZ) {
    OrbitCamera c;
    c.distance = 2;
    EXPECT_TRUE(c.eye().isApprox(Vec3(0, 0, 2), 1e-6f));
    // +X is to the right on screen.
    EXPECT_GT(toCamera(c, Vec3(1, 0, 0)).x(), 0.5f);
}

TEST(OrbitCamera, ProjectionMapsTheTargetToTheCenter) {
    OrbitCamera c;
    c.distance = 3;
    const Vec4 clip = c.projection(1.5f) * c.view() * Vec4(0, 0, 0, 1);
    EXPECT_NEAR(clip.x() / clip.w(), 0.0f, 1e-6f);
    EXPECT_NEAR(clip.y() / clip.w(), 0.0f, 1e-6f);
    const float depth = clip.z() / clip.w();
    EXPECT_GT(depth, -1.0f);
    EXPECT_LT(depth, 1.0f);
}

TEST(OrbitCamera, FrameFitsTheBounds) {
    OrbitCamera c;
    c.yaw = 0.3f;
    Bounds b{Vec3(-1, 0, -1), Vec3(3, 4, 1)};
    for (float aspect : {0.5f, 1.0f, 2.0f}) {
        c.frame(b, aspect);
        EXPECT_TRUE(c.target.isApprox(b.center()));
        // Every corner projects inside the viewport.
        for (int i = 0; i < 8; ++i) {
            const Vec3 p((i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(), (i & 4) ? b.max.z() : b.min.z());
            const Vec4 clip = c.projection(aspect) * c.view() * p.homogeneous();
            EXPECT_LE(std::abs(clip.x() / clip.w()), 1.0f) << aspect;
            EXPECT_LE(std::abs(clip.y() / clip.w()), 1.0f) << aspect;
        }
    }
    // Not absurdly far either: the sphere fills most of the narrower side.
    c.frame(b, 1.0f);
    EXPECT_LT(c.distance, 1.5f * b.radius() / std::sin(0.5f * c.fovY));
}

TEST(OrbitCamera, MouseDragsOrbitPanAndZoom) {
    OrbitCamera c;
    const Viewport vp{0, 0, 800, 600};
    c.drag(MouseButton::Left, 100, 0, vp);
    EXPECT_NE(c.yaw, 0.0f);
    EXPECT_EQ(c.target, Vec3::Zero());
    const float yaw = c.yaw;
    c.drag(MouseButton::Left, 0, 10000, vp);
    EXPECT_LT(c.pitch, 1.5708f);  // clamped short of the pole
    EXPECT_EQ(c.yaw, yaw);

    OrbitCamera p;
    p.drag(MouseButton::Middle, 100, 0, vp);  // drag right: the scene follows, the target goes left
    EXPECT_LT(p.target.x(), 0.0f);
    EXPECT_NEAR(p.distance, 3.0f, 1e-6f);
    // A pan of the full viewport height moves the target by the visible height at its depth.
    OrbitCamera q;
    q.drag(MouseButton::Middle, 0, 600, vp);
    EXPECT_NEAR(q.target.y(), 2.0f * 3.0f * std::tan(0.5f * q.fovY), 1e-4f);

    OrbitCamera z;
    z.drag(MouseButton::Right, 0, 50, vp);  // drag down: closer
    EXPECT_LT(z.distance, 3.0f);
    z.drag(MouseButton::Right, 0, -100, vp);
    EXPECT_GT(z.distance, 3.0f);
    OrbitCamera w;
    w.wheel(1);
    EXPECT_NEAR(w.distance, 2.7f, 1e-5f);
}

}  // namespace
}  // namespace marionette::render
