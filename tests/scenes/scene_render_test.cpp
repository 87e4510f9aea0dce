// Scenes in real pixels (offscreen EGL): shadows on the floor that follow the key light,
// the floor's reflection below the floor line fading with height, and instances drawn
// where their placements put them.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/scene/scene.hpp"
#include "render/camera.hpp"
#include "render/floor_reflection.hpp"
#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render_test_fixture.hpp"
#include "render/scene_view.hpp"
#include "render/shadow_map.hpp"
#include "test_support.hpp"

namespace marionette::render {
namespace {

constexpr int kSize = 240;

// A box column 0.4 wide and 2 tall, standing on y = 0 at the origin, on one joint.
CharacterPtr columnCharacter() {
    auto c = std::make_shared<Character>();
    c->name = "column";
    std::vector<Joint> joints(1);
    joints[0].name = "root";
    c->skeleton = Skeleton::fromJoints(joints, "column");
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    for (int k = 0; k < 8; ++k)
        c->mesh.positions.push_back(Vec3(k & 1 ? 0.2f : -0.2f, k & 2 ? 2.0f : 0.0f, k & 4 ? 0.2f : -0.2f));
    const std::uint32_t faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& f : faces) {
        c->mesh.triangles.push_back({f[0], f[1], f[2]});
        c->mesh.triangles.push_back({f[0], f[2], f[3]});
    }
    for (int k = 0; k < 8; ++k) c->weights.addRow({{0u, 1.0f}});
    validateCharacter(*c, "column");
    return c;
}

Eigen::Vector2f project(const OrbitCamera& camera, const Vec3& p) {
    const Vec4 clip = camera.projection(1.0f) * camera.view() * p.homogeneous();
    const Eigen::Vector2f ndc = clip.head<2>() / clip.w();
    return {(ndc.x() * 0.5f + 0.5f) * float(kSize), (0.5f - ndc.y() * 0.5f) * float(kSize)};
}

// The mean color of the 3x3 pixels around where p lands.
Vec3 colorAt(const Image& image, const OrbitCamera& camera, const Vec3& p) {
    const Eigen::Vector2f q = project(camera, p);
    Vec3 sum = Vec3::Zero();
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            sum += image.color(std::clamp(int(q.x()) + dx, 0, kSize - 1), std::clamp(int(q.y()) + dy, 0, kSize - 1));
    return sum / 9.0f;
}
float brightness(const Vec3& c) { return c.sum() / 3.0f; }
// How much redder than it is green or blue.
float redness(const Vec3& c) { return c.x() - std::max(c.y(), c.z()); }

class SceneRender : public RenderTest {
protected:

    Image render(const Scene& scene, const OrbitCamera& camera, const ViewOptions& options) {
        OffscreenFramebuffer fb(kSize, kSize, 1);
        renderer_->draw(scene, camera, options, {0, 0, kSize, kSize});
        Image image = fb.read();
        // MARIONETTE_TEST_IMAGES=DIR keeps every picture, to look at.
        if (const char* dir = std::getenv("MARIONETTE_TEST_IMAGES")) {
            static int count = 0;
            const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
            writeImage(std::string(dir) + "/" + info->name() + "-" + std::to_string(count++) + ".png", image);
        }
        return image;
    }
    // A column at the origin, lit from +X (the light shines towards +X and down, at 45
    // degrees): its shadow lies on the floor along +X.
    static Scene columnScene() {
        Scene s;
        s.instances.emplace_back(columnCharacter());
        s.settings.lightDirection = Vec3(1, -1, 0);
        return s;
    }
    // Looking down on the floor from +Z.
    static OrbitCamera downOnTheFloor() {
        OrbitCamera c;
        c.target = Vec3(0, 0.5f, 0);
        c.distance = 5.0f;
        setCameraAngles(c, 0, 35);
        return c;
    }
    static ViewOptions optionsFor(const Scene& s) {
        ViewOptions o;
        applySceneSettings(s.settings, o);
        return o;
    }

};

// Between the grid's lines (0.2 apart here), in the shadow of the column's middle.
const Vec3 kInShadow(0.7f, 0, 0.1f);
const Vec3 kMirrorSide(-0.7f, 0, 0.1f);

TEST_F(SceneRender, ShadowsAreOnByDefault) {
    EXPECT_TRUE(ViewOptions{}.showShadows);
    EXPECT_FALSE(ViewOptions{}.showReflection);
    EXPECT_TRUE(SceneSettings{}.shadows);
    EXPECT_FALSE(SceneSettings{}.reflection);
}

TEST_F(SceneRender, TheFloorUnderACharacterIsDarkerWithShadows) {
    Scene s = columnScene();
    const OrbitCamera camera = downOnTheFloor();
    ViewOptions o = optionsFor(s);
    const Image with = render(s, camera, o);
    o.showShadows = false;
    const Image without = render(s, camera, o);
    const float shaded = brightness(colorAt(with, camera, kInShadow));
    const float lit = brightness(colorAt(without, camera, kInShadow));
    EXPECT_LT(shaded, lit - 0.08f) << "in the shadow: " << shaded << " with, " << lit << " without";
    // Away from the shadow the floor is the same either way.
    EXPECT_NEAR(brightness(colorAt(with, camera, kMirrorSide)), brightness(colorAt(without, camera, kMirrorSide)), 0.01f);
}

TEST_F(SceneRender, TheShadowMovesWhenTheLightTurns) {
    Scene s = columnScene();
    const OrbitCamera camera = downOnTheFloor();
    const Image fromLeft = render(s, camera, optionsFor(s));
    s.settings.lightDirection = Vec3(-1, -1, 0);  // now shining towards -X
    const Image fromRight = render(s, camera, optionsFor(s));
    EXPECT_LT(brightness(colorAt(fromLeft, camera, kInShadow)), brightness(colorAt(fromRight, camera, kInShadow)) - 0.08f);
    EXPECT_LT(brightness(colorAt(fromRight, camera, kMirrorSide)), brightness(colorAt(fromLeft, camera, kMirrorSide)) - 0.08f);
}

TEST_F(SceneRender, ShadowsFollowThePlacement) {
    Scene s = columnScene();
    s.instances[0].placement.position = Vec3(0, 0, -1.2f);  // moved back: its shadow goes with it
    const OrbitCamera camera = downOnTheFloor();
    ViewOptions o = optionsFor(s);
    const Image with = render(s, camera, o);
    o.showShadows = false;
    const Image without = render(s, camera, o);
    const Vec3 movedShadow = kInShadow + Vec3(0, 0, -1.2f);
    EXPECT_LT(brightness(colorAt(with, camera, movedShadow)), brightness(colorAt(without, camera, movedShadow)) - 0.08f);
    EXPECT_NEAR(brightness(colorAt(with, camera, kInShadow)), brightness(colorAt(without, camera, kInShadow)), 0.01f);
}

TEST_F(SceneRender, ShadowsFollowThePose) {
    Scene s = columnScene();
    const OrbitCamera camera = downOnTheFloor();
    ViewOptions o = optionsFor(s);
    const Image rest = render(s, camera, o);
    // Leaning 40 degrees towards -X, against the light: its shadow shrinks back to its foot.
    s.instances[0].setJointTransform(0, 0, 0, 0.7f);
    const Image leaning = render(s, camera, o);
    o.showShadows = false;
    const Image unlit = render(s, camera, o);
    EXPECT_LT(brightness(colorAt(rest, camera, kInShadow)), brightness(colorAt(unlit, camera, kInShadow)) - 0.08f);
    EXPECT_NEAR(brightness(colorAt(leaning, camera, kInShadow)), brightness(colorAt(unlit, camera, kInShadow)), 0.01f)
        << "the shadow map was not made again for the new pose";
}

TEST_F(SceneRender, AReflectionAppearsBelowTheFloorLineFadingWithHeight) {
    Scene s = columnScene();
    s.instances[0].color = Vec3(0.9f, 0.1f, 0.1f);
    OrbitCamera camera = downOnTheFloor();
    setCameraAngles(camera, 0, 20);
    ViewOptions o = optionsFor(s);
    o.showShadows = false;
    const Image plain = render(s, camera, o);
    o.showReflection = true;
    const Image mirrored = render(s, camera, o);
    // The mirror image of the column's front face, near its foot and higher up.
    const Vec3 nearFoot(0, -0.3f, 0.2f), higher(0, -1.2f, 0.2f);
    EXPECT_GT(redness(colorAt(mirrored, camera, nearFoot)), 0.1f) << colorAt(mirrored, camera, nearFoot).transpose();
    EXPECT_LT(std::abs(redness(colorAt(plain, camera, nearFoot))), 0.03f) << "no reflection unless asked for";
    EXPECT_GT(redness(colorAt(mirrored, camera, nearFoot)), redness(colorAt(mirrored, camera, higher)) + 0.03f)
        << "the reflection fades with height";
    // Above the floor line nothing changed: the column itself.
    const Vec3 onColumn(0, 1.0f, 0.2f);
    EXPECT_LT((colorAt(mirrored, camera, onColumn) - colorAt(plain, camera, onColumn)).cwiseAbs().maxCoeff(), 0.01f);
}

TEST_F(SceneRender, NoReflectionFromBelowTheFloor) {
    Scene s = columnScene();
    s.instances[0].color = Vec3(0.9f, 0.1f, 0.1f);
    OrbitCamera camera = downOnTheFloor();
    camera.target = Vec3(0, -0.5f, 0);
    setCameraAngles(camera, 0, -20);
    ViewOptions o = optionsFor(s);
    const Image without = render(s, camera, o);
    o.showReflection = true;
    const Image with = render(s, camera, o);
    EXPECT_EQ(with.rgba, without.rgba);
}

TEST_F(SceneRender, TwoInstancesAppearWhereTheirPlacementsPutThem) {
    Scene s;
    s.instances.emplace_back(columnCharacter(), "red").color = Vec3(0.9f, 0.1f, 0.1f);
    s.instances.emplace_back(columnCharacter(), "blue").color = Vec3(0.1f, 0.2f, 0.9f);
    s.instances[0].placement.position = Vec3(-1, 0, 0);
    s.instances[1].placement.position = Vec3(1, 0, 0);
    OrbitCamera camera;
    camera.target = Vec3(0, 1, 0);
    camera.distance = 6;
    const Vec3 left(-1, 1, 0.2f), right(1, 1, 0.2f), middle(0, 1, 0.2f);
    const Image image = render(s, camera, optionsFor(s));
    EXPECT_GT(redness(colorAt(image, camera, left)), 0.2f) << colorAt(image, camera, left).transpose();
    const Vec3 r = colorAt(image, camera, right);
    EXPECT_GT(r.z(), r.x() + 0.2f) << r.transpose();
    EXPECT_LT(brightness(colorAt(image, camera, middle)), 0.45f) << "nothing between them";
    std::swap(s.instances[0].placement, s.instances[1].placement);
    const Image swapped = render(s, camera, optionsFor(s));
    EXPECT_GT(redness(colorAt(swapped, camera, right)), 0.2f);
    // Scaled: the red one twice as tall reaches y = 3.5.
    s.instances[0].placement.scale = Vec3::Constant(2);
    const Image tall = render(s, camera, optionsFor(s));
    EXPECT_GT(redness(colorAt(tall, camera, Vec3(1, 3.5f, 0.4f))), 0.2f);
    EXPECT_LT(redness(colorAt(swapped, camera, Vec3(1, 3.5f, 0.4f))), 0.05f);
}

TEST_F(SceneRender, GpuSkinnedScenesCastTheSameShadows) {
    Scene s = columnScene();
    s.instances[0].setJointTransform(0, 0, 0, 0.4f);  // leaning, so the skinning matters
    const OrbitCamera camera = downOnTheFloor();
    ViewOptions o = optionsFor(s);
    const Image cpu = render(s, camera, o);
    o.skinningDevice = SkinningDevice::Gpu;
    const Image gpu = render(s, camera, o);
    EXPECT_NEAR(brightness(colorAt(cpu, camera, kInShadow)), brightness(colorAt(gpu, camera, kInShadow)), 0.01f);
}

TEST(FloorMath, TheMirrorAndTheObliqueNearPlane) {
    const Mat4 m = mirrorAcross(0.5f);
    EXPECT_TRUE((m * Vec4(1, 2, 3, 1)).isApprox(Vec4(1, -1, 3, 1)));
    // The oblique projection clips exactly at the plane: a point on it lands on the near
    // plane (z = -w), one on the kept side inside the frustum.
    OrbitCamera camera;
    camera.distance = 4;
    setCameraAngles(camera, 0, 30);
    const Mat4 view = camera.view();
    const Vec4 worldPlane(0, -1, 0, 0);  // keep y <= 0
    const Mat4 clipped = obliqueProjection(camera.projection(1.0f), view.inverse().transpose() * worldPlane);
    const Vec4 onPlane = clipped * view * Vec4(0.3f, 0, 0.2f, 1);
    EXPECT_NEAR(onPlane.z() / onPlane.w(), -1.0f, 1e-3f);
    const Vec4 below = clipped * view * Vec4(0, -0.5f, 0, 1);
    EXPECT_GT(below.z() / below.w(), -1.0f);
    EXPECT_LT(below.z() / below.w(), 1.0f);
    const Vec4 above = clipped * view * Vec4(0, 0.5f, 0, 1);
    EXPECT_LT(above.z() / above.w(), -1.0f);
}

TEST(FloorMath, TheLightsBoxHoldsTheCasters) {
    const Mat4 light = lightViewProjection(Vec3(0.3f, -1, 0.2f), Vec3(1, 2, 3), 1.5f);
    for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-0.6f, 0.6f, -0.5f)}) {
        const Vec4 p = light * (Vec3(1, 2, 3) + 1.5f * d.normalized()).homogeneous();
        EXPECT_LE(p.head<3>().cwiseAbs().maxCoeff(), 1.0f + 1e-5f) << d.transpose();
    }
    // Nearer the light is nearer in depth.
    const Vec4 high = light * Vec4(1, 3, 3, 1), low = light * Vec4(1, 1, 3, 1);
    EXPECT_LT(high.z(), low.z());
}

}  // namespace
}  // namespace marionette::render
