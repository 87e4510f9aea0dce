// Offscreen renders checked pixel by pixel, with tolerance, on EGL's surfaceless platform.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <cstdlib>
#include <stdexcept>

#include "core/io/asset_spec.hpp"
#include "core/scene/scene.hpp"
#include "render/floor_grid.hpp"
#include "render/gpu_skinning.hpp"
#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render_test_fixture.hpp"
#include "render/skeleton_geometry.hpp"
#include "render/weight_colors.hpp"
#include "test_scene.hpp"
#include "test_support.hpp"

namespace marionette::render {
namespace {

constexpr int kSize = 200;

class OffscreenRender : public RenderTest {
protected:

    // A picture of `scene` with `options`, from the front camera; no multisampling, so
    // edges are exact.
    Image render(const Scene& scene, const ViewOptions& options, const OrbitCamera& camera = test::frontCamera()) {
        OffscreenFramebuffer fb(kSize, kSize, 1);
        renderer_->draw(scene, camera, options, {0, 0, kSize, kSize});
        return fb.read();
    }
    // A scene of just `posed`.
    Image render(const Instance& posed, const ViewOptions& options, const OrbitCamera& camera = test::frontCamera()) {
        Scene scene;
        scene.instances.push_back(posed);
        return render(scene, options, camera);
    }
    static ViewOptions bare() {
        ViewOptions o;
        o.showFloor = false;
        o.backgroundTop = o.backgroundBottom = Vec3(0, 0, 0);  // plain black: anything drawn shows
        return o;
    }
    static bool isBackground(const Vec3& c) { return c.maxCoeff() < 0.02f; }

};

// The device platform is tried first (NVIDIA's driver offers one without X); where no
// device gives a context with a GPU, Mesa's surfaceless platform is used; platform() says
// which one it got.
TEST_F(OffscreenRender, TheContextIsCoreProfileOnTheDeviceOrSurfacelessPlatform) {
    GLint mask = 0;
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask " << mask;
    EXPECT_FALSE(mask & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT) << "profile mask " << mask;
    EXPECT_GE(epoxy_gl_version(), 33);
    const std::string platform = context_->platform();
    const std::vector<std::string>& attempts = context_->attempts();
    std::string tried;
    for (const auto& a : attempts) tried += "\n  " + a;
    ASSERT_FALSE(attempts.empty());
    EXPECT_TRUE(platform == "device" || platform == "surfaceless") << platform;
    if (!std::getenv("MARIONETTE_EGL_PLATFORM")) {
        EXPECT_EQ(attempts.front().rfind("device: ", 0), 0u) << tried;
    }
    EXPECT_EQ(attempts.back().rfind(platform + ": ", 0), 0u) << tried;  // the last one tried is the one used
    EXPECT_NE(attempts.back().find(": OpenGL "), std::string::npos) << tried;
    // Mesa's software device is passed over for the surfaceless platform, which is the same.
    if (platform == "surfaceless" && attempts.front().find("(software)") != std::string::npos) {
        EXPECT_NE(attempts.front().find("passed over"), std::string::npos) << tried;
    }
}

// Each platform alone, as MARIONETTE_EGL_PLATFORM picks it, draws the same picture. On a
// machine without a GPU the device platform runs on Mesa's software device, so its code is
// exercised here too (where EGL has no device platform at all, that half is skipped).
TEST_F(OffscreenRender, EachPlatformAloneDrawsTheSamePicture) {
    Instance bar(test::barCharacter());
    const Image expected = render(bar, bare());
    for (const char* name : {"device", "surfaceless"}) {
        ::setenv("MARIONETTE_EGL_PLATFORM", name, 1);
        try {
            OffscreenContext context;
            EXPECT_EQ(context.platform(), name);
            Renderer renderer;
            OffscreenFramebuffer fb(kSize, kSize, 1);
            Scene scene;
            scene.instances.push_back(bar);
            renderer.draw(scene, test::frontCamera(), bare(), {0, 0, kSize, kSize});
            const Image image = fb.read();
            int differing = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x) differing += test::difference(image.color(x, y), expected.color(x, y)) > 0.02f;
            EXPECT_LT(differing, kSize * kSize / 200) << name << ": " << renderer.glDescription();
        } catch (const std::runtime_error& e) {
            const bool noDevicePlatform = std::string(e.what()).find("EGL has no device platform") != std::string::npos;
            if (std::string(name) != "device" || !noDevicePlatform) ADD_FAILURE() << name << ": " << e.what();
        }
    }
    ::unsetenv("MARIONETTE_EGL_PLATFORM");
    context_->makeCurrent();
    ::setenv("MARIONETTE_EGL_PLATFORM", "vulkan", 1);
    try {
        OffscreenContext context;
        ADD_FAILURE() << "MARIONETTE_EGL_PLATFORM=vulkan was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("give device or surfaceless"), std::string::npos) << e.what();
    }
    ::unsetenv("MARIONETTE_EGL_PLATFORM");
    context_->makeCurrent();
}

TEST_F(OffscreenRender, MeshCoversWhereItProjects) {
    Instance bar(test::barCharacter());
    const Image image = render(bar, bare());
    const OrbitCamera camera = test::frontCamera();
    // Inside the bar's outline (a little in from its edges): lit mesh.
    for (float x : {0.1f, 0.5f, 1.0f, 1.5f, 1.9f})
        for (float y : {-0.15f, 0.0f, 0.15f})
            EXPECT_FALSE(isBackground(test::colorAt(image, test::project(camera, kSize, kSize, Vec3(x, y, 0.2f)))))
                << x << ", " << y;
    // Outside it: background.
    for (const Vec3& p : {Vec3(1, 0.35f, 0), Vec3(1, -0.35f, 0), Vec3(-0.2f, 0, 0), Vec3(2.2f, 0, 0)})
        EXPECT_TRUE(isBackground(test::colorAt(image, test::project(camera, kSize, kSize, p)))) << p.transpose();
    // The image corners are background too.
    EXPECT_TRUE(isBackground(image.color(0, 0)));
    EXPECT_TRUE(isBackground(image.color(kSize - 1, kSize - 1)));
}

TEST_F(OffscreenRender, FlatShadingGivesEachFaceOneNormal) {
    // The bar's front face, near its top and bottom edges: one face, so one shade when flat;
    // smooth shading bends the normals towards the top and bottom faces there.
    Instance bar(test::barCharacter());
    const OrbitCamera camera = test::frontCamera();
    const Vec3 nearTop(0.5f, 0.17f, 0.2f), nearBottom(0.5f, -0.17f, 0.2f);
    auto at = [&](const Image& image, const Vec3& p) { return test::colorAt(image, test::project(camera, kSize, kSize, p)); };
    ViewOptions o = bare();
    const Image flat = render(bar, o);
    EXPECT_LT(test::difference(at(flat, nearTop), at(flat, nearBottom)), 0.03f);
    // Seen from above, the top and front faces face different ways, so they differ in shade.
    OrbitCamera above = camera;
    above.pitch = 0.6f;
    const Image tilted = render(bar, o, above);
    const Vec3 top = test::colorAt(tilted, test::project(above, kSize, kSize, Vec3(0.5f, 0.2f, 0)));
    const Vec3 front = test::colorAt(tilted, test::project(above, kSize, kSize, Vec3(0.5f, 0, 0.2f)));
    EXPECT_GT(test::difference(top, front), 0.05f) << top.transpose() << " / " << front.transpose();

    o.shading = Shading::Smooth;
    const Image smooth = render(bar, o);
    EXPECT_GT(test::difference(at(smooth, nearTop), at(smooth, nearBottom)), 0.05f);
    o.skinningDevice = SkinningDevice::Gpu;  // the shader's own normals agree
    const Image gpuSmooth = render(bar, o);
    EXPECT_LT(test::difference(at(gpuSmooth, nearTop), at(smooth, nearTop)), 0.03f);
}

TEST_F(OffscreenRender, BackgroundIsAVerticalGradient) {
    Instance bar(test::barCharacter());
    ViewOptions o = bare();
    o.showMesh = false;
    o.backgroundTop = Vec3(0, 0, 1);
    o.backgroundBottom = Vec3(1, 0, 0);
    const Image image = render(bar, o);
    EXPECT_GT(image.color(5, 2).z(), 0.95f);
    EXPECT_GT(image.color(5, kSize - 3).x(), 0.95f);
    EXPECT_NEAR(image.color(5, kSize / 2).x(), 0.5f, 0.05f);
}

TEST_F(OffscreenRender, PosedLimbMovesWhereThePoseSays) {
    Instance bar(test::barCharacter());
    const OrbitCamera camera = test::frontCamera();
    const Vec3 tipRest(1.75f, 0, 0.2f), tipRaised(1.0f, 0.75f, 0.2f);
    const Image rest = render(bar, bare());
    EXPECT_FALSE(isBackground(test::colorAt(rest, test::project(camera, kSize, kSize, tipRest))));
    EXPECT_TRUE(isBackground(test::colorAt(rest, test::project(camera, kSize, kSize, tipRaised))));

    bar.setJointTransform(1, 0, 0, 1.5707963f);  // the tip turns 90 degrees about z: it points up
    const Image raised = render(bar, bare());
    EXPECT_TRUE(isBackground(test::colorAt(raised, test::project(camera, kSize, kSize, tipRest))));
    EXPECT_FALSE(isBackground(test::colorAt(raised, test::project(camera, kSize, kSize, tipRaised))));
    // The root half did not move.
    EXPECT_FALSE(isBackground(test::colorAt(raised, test::project(camera, kSize, kSize, Vec3(0.4f, 0, 0.2f)))));
}

TEST_F(OffscreenRender, SkeletonViewDrawsBoxesAndSpheres) {
    Instance bar(test::barCharacter());
    ViewOptions o = bare();
    o.showMesh = false;
    o.showSkeleton = true;
    o.jointRadius = 0.15f;   // larger than the box, so a sphere shows round its joint
    o.boneHalfWidth = 0.05f;
    const OrbitCamera camera = test::frontCamera();
    const Image image = render(bar, o);
    // The bone's box from the root to the tip: light gray (no channel dominates).
    const Vec3 bone = test::colorAt(image, test::project(camera, kSize, kSize, Vec3(0.5f, 0, 0.05f)));
    EXPECT_FALSE(isBackground(bone));
    EXPECT_LT(bone.maxCoeff() - bone.minCoeff(), 0.15f) << bone.transpose();
    // Beside the box but within the sphere's radius, at both joints: the spheres, blue-ish.
    for (const Vec3& joint : {Vec3(0, 0, 0), Vec3(1, 0, 0)}) {
        const Vec3 sphere = test::colorAt(image, test::project(camera, kSize, kSize, joint + Vec3(0, 0.1f, 0.1f)));
        EXPECT_FALSE(isBackground(sphere)) << joint.transpose();
        EXPECT_GT(sphere.z(), sphere.x() + 0.1f) << sphere.transpose();
    }
    // Off the bone, away from both joints: nothing.
    EXPECT_TRUE(isBackground(test::colorAt(image, test::project(camera, kSize, kSize, Vec3(0.5f, 0.12f, 0)))));
    // The box is only as wide as asked: 0.05 from the axis is in, 0.08 is out.
    EXPECT_FALSE(isBackground(test::colorAt(image, test::project(camera, kSize, kSize, Vec3(0.5f, 0.04f, 0.05f)))));
    EXPECT_TRUE(isBackground(test::colorAt(image, test::project(camera, kSize, kSize, Vec3(0.5f, 0.08f, 0.05f)))));

    // The skeleton follows the pose: turning the root 90 degrees about z swings the bone up.
    Instance turned(test::barCharacter());
    turned.setJointTransform(0, 0, 0, 1.5707963f);
    const Image up = render(turned, o);
    EXPECT_TRUE(isBackground(test::colorAt(up, test::project(camera, kSize, kSize, Vec3(0.5f, 0, 0.05f)))));
    EXPECT_FALSE(isBackground(test::colorAt(up, test::project(camera, kSize, kSize, Vec3(0, 0.5f, 0.05f)))));

    // A selected joint and its bones are highlighted (orange: red over blue).
    o.selectedJoints = {{0, 0}};
    const Image selected = render(bar, o);
    const Vec3 highlighted = test::colorAt(selected, test::project(camera, kSize, kSize, Vec3(0.5f, 0, 0.05f)));
    EXPECT_GT(highlighted.x(), highlighted.z() + 0.3f) << highlighted.transpose();
}

TEST_F(OffscreenRender, SkeletonSkipsZeroLengthBones) {
    // A joint on top of its parent (the course models have four) draws no box and no NaNs.
    auto c = std::make_shared<Character>();
    std::vector<Joint> joints(3);
    joints[1].parent = 0;
    joints[2].parent = 1;
    joints[2].rest.translation = Vec3(1, 0, 0);
    c->skeleton = Skeleton::fromJoints(joints);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    Instance posed(c);
    ViewOptions o = bare();
    o.showSkeleton = true;
    const Image image = render(posed, o);
    const Vec3 bone = test::colorAt(image, test::project(test::frontCamera(), kSize, kSize, Vec3(0.5f, 0, 0.02f)));
    EXPECT_FALSE(isBackground(bone));
}

TEST_F(OffscreenRender, AxesShowWhenEnabled) {
    Instance bar(test::barCharacter());
    ViewOptions o = bare();
    o.showMesh = false;
    OrbitCamera camera = test::frontCamera();
    camera.yaw = 0.5f;
    camera.pitch = 0.5f;  // so the z axis does not point at the eye
    const Image without = render(bar, o, camera);
    o.showAxes = true;
    const Image with = render(bar, o, camera);
    // The axes are 0.6 scene radii long (the bar's radius is about 1.02): look near 0.3 along
    // each, in a small neighbourhood (the bars are thin), for its own color.
    auto dominates = [&](const Vec3& p, int channel) {
        const Eigen::Vector2f at = test::project(camera, kSize, kSize, p);
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const Vec3 c = test::colorAt(with, at + Eigen::Vector2f(float(dx), float(dy)));
                Vec3 others = c;
                others[channel] = 0;
                if (c[channel] > others.maxCoeff() + 0.2f) return true;
            }
        return false;
    };
    EXPECT_TRUE(dominates(Vec3(0.3f, 0, 0), 0));
    EXPECT_TRUE(dominates(Vec3(0, 0.3f, 0), 1));
    EXPECT_TRUE(dominates(Vec3(0, 0, 0.3f), 2));
    EXPECT_TRUE(isBackground(test::colorAt(without, test::project(camera, kSize, kSize, Vec3(0.3f, 0, 0)))));
}

TEST_F(OffscreenRender, FloorShowsWhenEnabled) {
    Instance bar(test::barCharacter());
    ViewOptions o = bare();
    o.showMesh = false;
    OrbitCamera camera = test::frontCamera();
    camera.pitch = 0.6f;  // look down on the floor
    const Image without = render(bar, o, camera);
    o.showFloor = true;
    const Image with = render(bar, o, camera);
    // Along a line of the grid, near the middle, the floor lights pixels the bare render left black.
    const GridLayout grid = gridLayoutFor({Vec3(0, -0.2f, -0.2f), Vec3(2, 0.2f, 0.2f)});
    int lit = 0, checked = 0;
    for (int i = -2; i <= 2; ++i) {
        const Vec3 onLine = grid.center + Vec3(float(i) * 0.5f * grid.spacing, 0, 0);
        const Eigen::Vector2f p = test::project(camera, kSize, kSize, onLine);
        float brightest = 0;
        for (int dy = -1; dy <= 1; ++dy)  // the line is one pixel wide: look at its neighbourhood
            brightest = std::max(brightest, test::colorAt(with, p + Eigen::Vector2f(0, float(dy))).maxCoeff());
        ++checked;
        if (brightest > 0.15f) ++lit;
        EXPECT_TRUE(isBackground(test::colorAt(without, p)));
    }
    EXPECT_EQ(lit, checked);
}

TEST_F(OffscreenRender, ColorModesPaintTheWeights) {
    Instance bar(test::barCharacter());
    const OrbitCamera camera = test::frontCamera();
    const Vec3 rootSide(0.4f, 0, 0.2f), tipSide(1.6f, 0, 0.2f);
    auto at = [&](const Image& image, const Vec3& p) { return test::colorAt(image, test::project(camera, kSize, kSize, p)); };
    // Lit colors keep their hue: compare channel ratios with the joint's own color.
    auto sameHue = [](const Vec3& seen, const Vec3& expected) {
        return (seen / seen.maxCoeff() - expected / expected.maxCoeff()).cwiseAbs().maxCoeff() < 0.25f;
    };

    ViewOptions o = bare();
    o.colorMode = ColorMode::JointHues;
    const Image hues = render(bar, o);
    EXPECT_TRUE(sameHue(at(hues, rootSide), jointColor(0, 2))) << at(hues, rootSide).transpose();
    EXPECT_TRUE(sameHue(at(hues, tipSide), jointColor(1, 2))) << at(hues, tipSide).transpose();

    o.colorMode = ColorMode::WeightHeat;
    o.heatJoint = 1;
    const Image heat = render(bar, o);
    EXPECT_TRUE(sameHue(at(heat, tipSide), heatColor(1))) << at(heat, tipSide).transpose();
    EXPECT_TRUE(sameHue(at(heat, rootSide), heatColor(0))) << at(heat, rootSide).transpose();

    o.colorMode = ColorMode::InfluenceCount;
    const Image count = render(bar, o);
    EXPECT_TRUE(sameHue(at(count, Vec3(1.0f, 0, 0.2f)), influenceCountColor(2, 2)));
    EXPECT_TRUE(sameHue(at(count, rootSide), influenceCountColor(1, 2)));

    o.colorMode = ColorMode::Plain;
    const Image plain = render(bar, o);
    EXPECT_TRUE(sameHue(at(plain, tipSide), o.meshColor));
}

TEST_F(OffscreenRender, GpuSkinningAgreesWithTheCpu) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr model = loadCharacter(AssetSpec::fromArgument(courseModel(1)));
    Instance posed(model);
    for (int j = 0; j < model->skeleton.size(); ++j)
        posed.setJointTransform(j, 0.3f * std::sin(1.7f * j), 0.4f * std::cos(0.9f * j), 0.5f * std::sin(2.3f * j + 1));
    int checked = 0;
    for (const SkinningMethod* method : skinningMethods()) {
        if (!method->gpuVariant) continue;  // CPU-only methods are uploaded skinned
        ++checked;
        const std::vector<Vec3> cpu = posed.positions(*method);
        const std::vector<Vec3> gpu = renderer_->gpuSkinnedPositions(posed, *method);
        ASSERT_EQ(cpu.size(), gpu.size());
        float worst = 0;
        for (std::size_t v = 0; v < cpu.size(); ++v) worst = std::max(worst, (cpu[v] - gpu[v]).norm());
        EXPECT_LT(worst, 1e-4f) << method->id;
        // And the pose really moved the mesh (the comparison is not between two bind poses).
        float moved = 0;
        for (std::size_t v = 0; v < cpu.size(); ++v) moved = std::max(moved, (cpu[v] - model->mesh.positions[v]).norm());
        EXPECT_GT(moved, 0.05f);
    }
    EXPECT_GE(checked, 2);
}

TEST_F(OffscreenRender, GpuDualQuaternionsBlendAntipodalRotations) {
    // Root turned 100 degrees and tip 170 more about z: their quaternions, as converted from
    // the matrices, lie on opposite sides (q . q' < 0), and the half-and-half ring at x = 1
    // twists the wrong way round unless the blend flips one of them.
    Instance bar(test::barCharacter());
    bar.setJointTransform(0, 0, 0, 1.7453293f);
    bar.setJointTransform(1, 0, 0, 2.9670597f);
    const SkinningMethod& dqs = *findSkinningMethod("dqs");
    const std::vector<Vec3> cpu = bar.positions(dqs);
    const std::vector<Vec3> gpu = renderer_->gpuSkinnedPositions(bar, dqs);
    for (std::size_t v = 0; v < cpu.size(); ++v) EXPECT_LT((cpu[v] - gpu[v]).norm(), 1e-4f) << "vertex " << v;
}

TEST_F(OffscreenRender, GpuSkinnedPictureMatchesTheCpuOne) {
    Instance bar(test::barCharacter());
    bar.setJointTransform(1, 0, 0, 0.8f);
    ViewOptions o = bare();
    const Image cpu = render(bar, o);
    o.skinningDevice = SkinningDevice::Gpu;
    const Image gpu = render(bar, o);
    int differing = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) differing += test::difference(cpu.color(x, y), gpu.color(x, y)) > 0.1f;
    EXPECT_LT(differing, kSize * kSize / 500);  // at most a few edge pixels
}

TEST_F(OffscreenRender, ViewportSplitsDrawSideBySide) {
    Scene scene;
    scene.instances.emplace_back(test::barCharacter());
    OffscreenFramebuffer fb(kSize, kSize, 1);
    ViewOptions left = bare(), right = bare();
    right.backgroundTop = right.backgroundBottom = Vec3(0, 1, 0);
    OrbitCamera camera = test::frontCamera();
    renderer_->draw(scene, camera, left, {0, 0, kSize / 2, kSize});
    renderer_->draw(scene, camera, right, {kSize / 2, 0, kSize / 2, kSize});
    const Image image = fb.read();
    EXPECT_TRUE(isBackground(image.color(2, 2)));                  // the left half keeps its own background
    EXPECT_GT(image.color(kSize - 3, 2).y(), 0.95f);               // the right half has green
    EXPECT_FALSE(isBackground(image.color(kSize / 4, kSize / 2)));  // both halves show the bar at their centers
    EXPECT_FALSE(isBackground(image.color(3 * kSize / 4, kSize / 2)));
}

TEST_F(OffscreenRender, TheRendererDrawsFromAConstSceneAndChangesNothing) {
    Scene scene;
    scene.instances.emplace_back(test::barCharacter());
    scene.instances[0].setJointTransform(1, 0, 0, 0.8f);
    const Scene& constScene = scene;  // draw() takes nothing else
    const Pose before = scene.instances[0].pose();
    const std::uint64_t revision = scene.instances[0].poseRevision();
    for (SkinningDevice device : {SkinningDevice::Cpu, SkinningDevice::Gpu}) {
        ViewOptions o = bare();
        o.skinningDevice = device;
        o.showSkeleton = true;
        render(constScene, o);
        render(constScene, o);
    }
    // Forward kinematics ran once for all four draws (mesh and skeleton, CPU and GPU), and
    // the pose and method are as they were.
    EXPECT_EQ(scene.instances[0].forwardKinematicsRuns(), 1);
    EXPECT_EQ(scene.instances[0].poseRevision(), revision);
    EXPECT_TRUE(scene.instances[0].pose().nearlyEquals(before, 0));
    EXPECT_EQ(scene.instances[0].method, &defaultSkinningMethod());
    // A pane's method override draws another method without touching the instance.
    ViewOptions o = bare();
    o.methodOverride = findSkinningMethod("dqs");
    render(constScene, o);
    EXPECT_EQ(scene.instances[0].method, &defaultSkinningMethod());
}

TEST_F(OffscreenRender, TwoInstancesAppearWhereTheirPlacementPutsThem) {
    Scene scene;
    scene.instances.emplace_back(test::barCharacter());
    scene.instances.emplace_back(test::barCharacter());
    scene.instances[0].placement.position = Vec3(-1.5f, 0.8f, 0);
    scene.instances[1].placement.position = Vec3(0.5f, -0.8f, 0);
    scene.instances[1].placement.rotationDegrees = Vec3(0, 0, 90);  // stands up: x turns to y
    const OrbitCamera camera = test::frontCamera();
    const Image image = render(scene, bare(), camera);
    auto at = [&](const Vec3& p) { return test::colorAt(image, test::project(camera, kSize, kSize, p)); };
    EXPECT_FALSE(isBackground(at(Vec3(-1.5f + 1.0f, 0.8f, 0.2f))));  // the first bar's middle
    EXPECT_FALSE(isBackground(at(Vec3(0.5f, -0.8f + 1.0f, 0.2f))));  // the second, turned upright
    EXPECT_TRUE(isBackground(at(Vec3(0.5f + 1.0f, -0.8f, 0.2f))));   // where it would lie unturned
    EXPECT_TRUE(isBackground(at(Vec3(1.0f, 0, 0.2f))));              // where an unplaced bar would be
    // A hidden instance is not drawn.
    scene.instances[0].visible = false;
    const Image hidden = render(scene, bare(), camera);
    EXPECT_TRUE(isBackground(test::colorAt(hidden, test::project(camera, kSize, kSize, Vec3(-0.5f, 0.8f, 0.2f)))));
}

TEST(GpuSkinningVariants, EveryMethodsGpuVariantIsInTheRenderersTable) {
    for (const SkinningMethod* m : skinningMethods())
        if (m->gpuVariant) {
            EXPECT_NE(findGpuSkinningVariant(m->gpuVariant), nullptr) << m->id;
        }
    for (const GpuSkinningVariant& v : gpuSkinningVariants()) {
        EXPECT_GT(v.shaderMode, 0) << v.id;  // 0 means "already skinned"
        EXPECT_LE(v.texelsPerJoint, maxTexelsPerJoint()) << v.id;
        std::vector<float> texels;
        const AffineList two(2, Affine::Identity());
        v.jointTexels(two, texels);
        EXPECT_EQ(texels.size(), std::size_t(2 * 4 * v.texelsPerJoint)) << v.id;
    }
}

}  // namespace
}  // namespace marionette::render
