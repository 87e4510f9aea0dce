// The projections tools draw and pick with: world to screen and back, per pane.
#include "app/tools/pane_view.hpp"

#include <gtest/gtest.h>

#include "core/builtin/builtin_characters.hpp"
#include "core/psd/pose_space_deformer.hpp"

namespace marionette::app {
namespace {

render::OrbitCamera camera() {
    render::OrbitCamera c;
    c.target = Vec3(0.2f, 1.0f, -0.3f);
    c.distance = 4.0f;
    c.yaw = 0.6f;
    c.pitch = 0.3f;
    return c;
}

// A pane right of a 330-unit panel, below a 20-unit menu bar, on a 2x high-DPI screen.
PaneView pane() { return PaneView({}, {330, 20, 1100, 700}, 2.0f, 1400, camera()); }

TEST(PaneView, TheViewportIsTheRectangleInFramebufferPixelsFromTheBottom) {
    const render::Viewport vp = pane().viewport();
    EXPECT_EQ(vp.x, 660);
    EXPECT_EQ(vp.width, 1540);
    EXPECT_EQ(vp.height, 1360);
    EXPECT_EQ(vp.y, 0);  // 1400 - 700 * 2
}

TEST(PaneView, TheCameraTargetIsInTheMiddle) {
    const auto p = pane().toScreen(camera().target);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x(), (330 + 1100) / 2.0f, 1e-3f);
    EXPECT_NEAR(p->y(), (20 + 700) / 2.0f, 1e-3f);
}

TEST(PaneView, UpInTheWorldIsUpOnTheScreen) {
    const PaneView v = pane();
    EXPECT_LT(v.toScreen(camera().target + Vec3(0, 0.5f, 0))->y(), v.toScreen(camera().target)->y());
}

TEST(PaneView, ARayThroughAPointMeetsWhatProjectsThere) {
    const PaneView v = pane();
    for (const Vec3& world : {Vec3(0, 0, 0), Vec3(1, 2, -1), Vec3(-0.5f, 0.3f, 0.8f)}) {
        const auto s = v.toScreen(world);
        ASSERT_TRUE(s);
        const Ray ray = v.rayThrough(s->x(), s->y());
        EXPECT_NEAR(ray.direction.norm(), 1.0f, 1e-5f);
        EXPECT_TRUE(ray.origin.isApprox(camera().eye(), 1e-5f));
        // The point lies on the ray.
        const float t = (world - ray.origin).dot(ray.direction);
        EXPECT_LT((ray.at(t) - world).norm(), 1e-3f) << world.transpose();
    }
}

TEST(PaneView, PointsBehindTheEyeHaveNoScreenPosition) {
    const PaneView v = pane();
    const Vec3 eye = camera().eye();
    const Vec3 behind = eye + (eye - camera().target);
    EXPECT_FALSE(v.toScreen(behind));
}

TEST(PaneView, WorldPerScreenUnitSizesThingsInPixels) {
    const PaneView v = pane();
    const Vec3 at = camera().target;
    const float step = v.worldPerScreenUnit(at) * 50.0f;
    // 50 screen units to the camera's right.
    const Mat3 cameraToWorld = v.view().topLeftCorner<3, 3>().transpose();
    const auto a = v.toScreen(at), b = v.toScreen(at + step * Vec3(cameraToWorld.col(0)));
    EXPECT_NEAR((*b - *a).norm(), 50.0f, 0.5f);
}

TEST(PaneView, LabelsSayTheMethodAndTheCaption) {
    Scene scene;
    scene.instances.emplace_back(makeBuiltinCharacter("humanoid"));
    EXPECT_EQ(PaneView({&scene, nullptr, {}}, {}, 1, 1, camera()).label(), defaultSkinningMethod().shortLabel);
    EXPECT_EQ(PaneView({&scene, findSkinningMethod("dqs"), "automatic weights"}, {}, 1, 1, camera()).label(),
              "DQS, automatic weights");
}

TEST(PaneView, LabelsSayWhenCorrectivesApply) {
    Scene scene;
    scene.instances.emplace_back(makeBuiltinCharacter("humanoid"));
    Instance& instance = scene.instances[0];
    // One example: the rest mesh itself, at a bent first joint's pose.
    PsdExample example{Pose::rest(instance.character().skeleton), instance.character().mesh.positions, "test"};
    example.pose.local[1].rotation = Quat(Eigen::AngleAxisf(0.7f, Vec3::UnitX())) * example.pose.local[1].rotation;
    instance.setCorrectives(std::make_shared<PoseSpaceDeformer>(instance.characterPtr(), std::vector{example}));
    EXPECT_EQ(PaneView({&scene, nullptr, {}}, {}, 1, 1, camera()).label(), std::string(defaultSkinningMethod().shortLabel) + " + PSD");
}

TEST(PaneRects, OneToThreeSideBySideFourInAGrid) {
    const ScreenRect area{100, 10, 900, 610};
    EXPECT_EQ(paneRects(area, 1).size(), 1u);
    const auto three = paneRects(area, 3);
    ASSERT_EQ(three.size(), 3u);
    EXPECT_FLOAT_EQ(three[1].x0, 100 + 800.0f / 3);
    EXPECT_FLOAT_EQ(three[2].x1, 900);
    EXPECT_FLOAT_EQ(three[2].y1, 610);
    const auto four = paneRects(area, 4);
    ASSERT_EQ(four.size(), 4u);
    EXPECT_FLOAT_EQ(four[3].x0, 500);
    EXPECT_FLOAT_EQ(four[3].y0, 310);
}

}  // namespace
}  // namespace marionette::app
