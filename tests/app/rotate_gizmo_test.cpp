// The rotate gizmo's geometry and drag arithmetic: which handle a press grabs, how the
// cursor's sweep becomes an angle about the grabbed axis (either way round, several turns),
// the trackball's axes, the x/y/z constraints and their second press, typed angles.
#include "app/tools/rotate_gizmo.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace marionette::app {
namespace {

constexpr float kPi = 3.14159265f;

// Looking down -z at the origin from 4 units away, a 1000 x 800 pane.
PaneView pane(float yaw = 0.0f) {
    render::OrbitCamera c;
    c.distance = 4.0f;
    c.yaw = yaw;
    return PaneView({}, {0, 0, 1000, 800}, 1.0f, 800, c);
}

// A joint at the origin turned 90 degrees about y: its x axis points along world -z.
Affine turnedJoint() {
    Affine a = Affine::Identity();
    a.rotate(Eigen::AngleAxisf(kPi / 2, Vec3::UnitY()));
    return a;
}

Vec2 centerOf(const PaneView& p) { return *p.toScreen(Vec3::Zero()); }

TEST(RotateGizmo, RingsKeepTheirSizeOnScreenAndFollowTheFrame) {
    const PaneView p = pane();
    const RotateGizmo world = RotateGizmo::at(p, turnedJoint(), GizmoFrame::World);
    const RotateGizmo local = RotateGizmo::at(p, turnedJoint(), GizmoFrame::Local);
    EXPECT_TRUE(world.axes.isApprox(Mat3::Identity()));
    EXPECT_TRUE(local.axes.col(0).isApprox(Vec3(0, 0, -1), 1e-5f));
    // The z ring (facing the camera) is a circle of kScreenRadius on screen.
    for (const Vec3& q : world.ring(2, 16))
        EXPECT_NEAR((*p.toScreen(q) - centerOf(p)).norm(), RotateGizmo::kScreenRadius, 0.5f);
}

TEST(RotateGizmo, APressGrabsTheNearestRingOrTheTrackballInside) {
    const PaneView p = pane();
    const RotateGizmo g = RotateGizmo::at(p, Affine::Identity(), GizmoFrame::World);
    const Vec2 c = centerOf(p);
    const float r = RotateGizmo::kScreenRadius;
    // The z ring is the circle; the x ring is edge-on, a vertical line; the y ring a horizontal one.
    EXPECT_EQ(g.grip(p, c.x() + r * 0.7071f, c.y() - r * 0.7071f), GizmoGrip::Z);
    EXPECT_EQ(g.grip(p, c.x() + 2, c.y() - 0.5f * r), GizmoGrip::X);
    EXPECT_EQ(g.grip(p, c.x() + 0.5f * r, c.y() + 2), GizmoGrip::Y);
    EXPECT_EQ(g.grip(p, c.x() + 0.4f * r, c.y() + 0.4f * r), GizmoGrip::Trackball);
    EXPECT_EQ(g.grip(p, c.x() + 2 * r, c.y()), GizmoGrip::None);
}

TEST(GizmoDrag, ASweepTurnsAboutTheGrabbedAxisEitherWayAndRoundAgain) {
    const PaneView p = pane();
    const RotateGizmo g = RotateGizmo::at(p, Affine::Identity(), GizmoFrame::World);
    const Vec2 c = centerOf(p);
    const float r = RotateGizmo::kScreenRadius;
    GizmoDrag d(g, GizmoGrip::Z, GizmoFrame::World, c + Vec2(r, 0), p, Mat3::Identity());
    // One and a half turns counterclockwise on screen, in small steps: +z points at the eye.
    for (int k = 1; k <= 48; ++k) {
        const float a = 3 * kPi * float(k) / 48;
        d.moveTo(c + r * Vec2(std::cos(a), -std::sin(a)), p);
    }
    const Eigen::AngleAxisf turned(d.rotation());
    EXPECT_NEAR(turned.angle(), kPi, 1e-3f);  // 540 degrees is a half turn
    EXPECT_NE(d.describe().find("540.0"), std::string::npos) << d.describe();
    // Seen from behind (yaw 180 degrees), the same sweep turns the other way round z.
    const PaneView back = pane(kPi);
    GizmoDrag e(RotateGizmo::at(back, Affine::Identity(), GizmoFrame::World), GizmoGrip::Z, GizmoFrame::World,
                centerOf(back) + Vec2(r, 0), back, Mat3::Identity());
    e.moveTo(centerOf(back) + Vec2(0, -r), back);
    const Vec3 v = e.rotation() * Vec3::UnitX();
    EXPECT_NEAR(v.y(), -1.0f, 1e-3f);
}

TEST(GizmoDrag, TheTrackballTurnsRightAboutUpAndDownAboutRight) {
    const PaneView p = pane();
    const RotateGizmo g = RotateGizmo::at(p, Affine::Identity(), GizmoFrame::World);
    const Vec2 c = centerOf(p);
    GizmoDrag right(g, GizmoGrip::Trackball, GizmoFrame::World, c, p, Mat3::Identity());
    right.moveTo(c + Vec2(90, 0), p);
    EXPECT_TRUE(right.axis().isApprox(Vec3::UnitY(), 1e-4f));
    EXPECT_NEAR(Eigen::AngleAxisf(right.rotation()).angle(), 45.0f * kPi / 180, 1e-4f) << "half a degree a unit";
    // The point nearest the eye moves right.
    EXPECT_GT((right.rotation() * Vec3::UnitZ()).x(), 0.5f);
    GizmoDrag down(g, GizmoGrip::Trackball, GizmoFrame::World, c, p, Mat3::Identity());
    down.moveTo(c + Vec2(0, 60), p);
    EXPECT_LT((down.rotation() * Vec3::UnitZ()).y(), -0.4f) << "and down";
}

TEST(GizmoDrag, AxisKeysConstrainAndASecondPressSwitchesTheFrame) {
    const PaneView p = pane();
    const Mat3 local = turnedJoint().linear();
    const RotateGizmo g = RotateGizmo::at(p, turnedJoint(), GizmoFrame::Local);
    GizmoDrag d(g, GizmoGrip::Trackball, GizmoFrame::Local, centerOf(p) + Vec2(10, 0), p, local);
    d.constrain(0);
    EXPECT_EQ(d.grip(), GizmoGrip::X);
    EXPECT_TRUE(d.axis().isApprox(Vec3(0, 0, -1), 1e-5f)) << "the joint's x";
    d.constrain(0);
    EXPECT_EQ(d.frame(), GizmoFrame::World);
    EXPECT_TRUE(d.axis().isApprox(Vec3::UnitX(), 1e-5f)) << "the world's x";
    d.constrain(2);
    EXPECT_TRUE(d.axis().isApprox(Vec3::UnitZ(), 1e-5f));
}

TEST(GizmoDrag, ATypedNumberIsTheAngleExactly) {
    const PaneView p = pane();
    const RotateGizmo g = RotateGizmo::at(p, Affine::Identity(), GizmoFrame::World);
    GizmoDrag d(g, GizmoGrip::X, GizmoFrame::World, centerOf(p), p, Mat3::Identity());
    d.moveTo(centerOf(p) + Vec2(30, 40), p);
    for (char c : std::string("12.5")) EXPECT_TRUE(d.type(c));
    EXPECT_FALSE(d.type('x'));
    EXPECT_FALSE(d.type('.')) << "one decimal point";
    EXPECT_EQ(d.typedDegrees(), 12.5f);
    EXPECT_TRUE(d.type('-'));
    EXPECT_EQ(d.typedDegrees(), -12.5f);
    const Eigen::AngleAxisf a(d.rotation());
    EXPECT_NEAR(a.angle(), 12.5f * kPi / 180, 1e-6f);
    EXPECT_TRUE((a.axis() * (a.axis().x() < 0 ? -1.0f : 1.0f)).isApprox(Vec3::UnitX(), 1e-5f));
    EXPECT_NE(d.describe().find("-12.5|"), std::string::npos) << d.describe();
    for (int k = 0; k < 5; ++k) d.backspace();
    EXPECT_FALSE(d.typedDegrees().has_value());
    // Typed with no axis: about the view direction.
    GizmoDrag free(g, GizmoGrip::Trackball, GizmoFrame::World, centerOf(p), p, Mat3::Identity());
    free.type('9');
    free.type('0');
    EXPECT_TRUE(free.axis().isApprox(Vec3::UnitZ(), 1e-5f));
    EXPECT_NEAR(Eigen::AngleAxisf(free.rotation()).angle(), kPi / 2, 1e-5f);
}

TEST(LimitArc, RunsFromTheLowBoundToTheHighOneAboutTheAxisThroughWhereTheJointIsNow) {
    // An angle about z at 30 degrees within [-90, 45]: the reference (where the point is now)
    // is x; the low end lies 120 degrees clockwise of it, the high end 15 counterclockwise.
    const Vec3 c(1, 2, 3);
    const LimitArc arc = limitArc(c, 2.0f, Vec3::UnitZ(), Vec3::UnitX(), 30 * kPi / 180, -90 * kPi / 180, 45 * kPi / 180);
    ASSERT_GE(arc.points.size(), 3u);
    EXPECT_TRUE(arc.now.isApprox(c + 2.0f * Vec3::UnitX(), 1e-5f));
    const float a = -120 * kPi / 180, b = 15 * kPi / 180;
    EXPECT_TRUE(arc.points.front().isApprox(c + 2.0f * Vec3(std::cos(a), std::sin(a), 0), 1e-5f)) << arc.points.front().transpose();
    EXPECT_TRUE(arc.points.back().isApprox(c + 2.0f * Vec3(std::cos(b), std::sin(b), 0), 1e-5f)) << arc.points.back().transpose();
    for (const Vec3& p : arc.points) {
        EXPECT_NEAR((p - c).norm(), 2.0f, 1e-5f);
        EXPECT_NEAR(p.z(), c.z(), 1e-5f) << "in the plane of the axis' ring";
    }
}

TEST(SwingConeRim, LiesOnTheSphereAtTheConesAngleFromTheBoneAllRound) {
    const Vec3 c(1, 2, 3), axis = Vec3(1, 1, 0).normalized();
    const float half = 50 * kPi / 180;
    const std::vector<Vec3> rim = swingConeRim(c, 2.0f, axis, half, 64);
    ASSERT_EQ(rim.size(), 64u);
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : rim) {
        EXPECT_NEAR((p - c).norm(), 2.0f, 1e-5f) << "on the sphere about the joint";
        EXPECT_NEAR(std::acos((p - c).normalized().dot(axis)), half, 1e-4f) << "at the cone's angle from the bone";
        mean += p / 64.0f;
    }
    // All round the bone: the rim's center lies on the axis.
    EXPECT_LT((mean - (c + 2.0f * std::cos(half) * axis)).norm(), 1e-5f);
    // Neighbouring points are one 64th of the circle apart.
    EXPECT_NEAR((rim[1] - rim[0]).norm(), 2 * 2.0f * std::sin(half) * std::sin(kPi / 64), 1e-5f);
}

}  // namespace
}  // namespace marionette::app
