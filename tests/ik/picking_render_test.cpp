// Picking against real pixels: a posed character is rendered offscreen with one joint's
// weights as a heat map, under CPU and under GPU skinning; wherever the picture shows that
// joint's weight high (red), a click on the pixel must pick that joint, and where it shows
// the weight low (blue), it must not. Done for the joints that cover most of the mesh, on
// the built-in humanoid and a course model.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/builtin/builtin_characters.hpp"
#include "core/scene/picking.hpp"
#include "render/offscreen_context.hpp"
#include "render/pick_ray.hpp"
#include "render/renderer.hpp"
#include "test_support.hpp"

namespace marionette {
namespace {

constexpr int kSize = 128;

// The joints that dominate the most vertices.
std::vector<int> largestRegions(const Character& c, int count) {
    std::map<int, int> vertices;
    for (int v = 0; v < c.weights.vertexCount(); ++v) {
        int best = -1;
        float most = 0;
        for (std::uint32_t k = c.weights.offsets[v]; k < c.weights.offsets[v + 1]; ++k)
            if (c.weights.weights[k] > most) most = c.weights.weights[k], best = static_cast<int>(c.weights.joints[k]);
        ++vertices[best];
    }
    std::vector<std::pair<int, int>> sorted;
    for (auto [joint, n] : vertices) sorted.push_back({n, joint});
    std::sort(sorted.rbegin(), sorted.rend());
    std::vector<int> out;
    for (int k = 0; k < count && k < static_cast<int>(sorted.size()); ++k) out.push_back(sorted[k].second);
    return out;
}

void checkPicksAgainstPixels(const CharacterPtr& c, const char* name) {
    render::OffscreenContext context;
    render::Renderer renderer;
    Scene scene;
    scene.instances.emplace_back(c);
    Instance& instance = scene.instances[0];
    for (int j = 0; j < c->skeleton.size(); ++j)
        instance.setJointTransform(j, 0.35f * std::sin(1.7f * j), 0.3f * std::cos(0.9f * j), 0.4f * std::sin(2.3f * j + 1));
    // The GPU's skinned positions are the CPU's, within 1e-4: the premise of an exact pick.
    const std::vector<Vec3> gpu = renderer.gpuSkinnedPositions(instance, *instance.method);
    for (std::size_t v = 0; v < gpu.size(); ++v) ASSERT_LT((gpu[v] - instance.positions()[v]).norm(), 1e-4f);

    render::OrbitCamera camera;
    camera.yaw = 0.4f;
    camera.pitch = 0.2f;
    camera.frame(boundsOf(instance.positions()));
    const render::Viewport viewport{0, 0, kSize, kSize};
    ScenePicker picker;
    for (render::SkinningDevice device : {render::SkinningDevice::Cpu, render::SkinningDevice::Gpu}) {
        int shown = 0;
        for (int joint : largestRegions(*c, 8)) {
            render::ViewOptions o;
            o.showFloor = false;
            o.backgroundTop = o.backgroundBottom = Vec3::Zero();
            o.colorMode = render::ColorMode::WeightHeat;
            o.heatJoint = joint;
            o.skinningDevice = device;
            render::OffscreenFramebuffer fb(kSize, kSize, 1);
            renderer.draw(scene, camera, o, viewport);
            const render::Image image = fb.read();
            int hot = 0, cold = 0, wrong = 0;
            for (int y = 0; y < kSize; y += 2)
                for (int x = 0; x < kSize; x += 2) {
                    const Vec3 color = image.color(x, y);
                    const std::optional<PickHit> hit = picker.pickMesh(scene, render::pixelRay(camera, viewport, x + 0.5f, y + 0.5f));
                    const bool drawn = color.maxCoeff() > 0.02f;
                    // A hit where the picture shows the mesh, and none where it shows nothing (but its edges).
                    if (drawn != hit.has_value()) {
                        ++wrong;
                        continue;
                    }
                    if (!hit) continue;
                    if (color.x() - color.z() > 0.3f) {
                        ++hot;
                        wrong += hit->joint.joint != joint;
                    } else if (color.z() - color.x() > 0.3f) {
                        ++cold;
                        wrong += hit->joint.joint == joint;
                    }
                }
            const char* where = device == render::SkinningDevice::Gpu ? "GPU" : "CPU";
            shown += hot >= 20;  // a region seen from this side, big enough to click inside
            EXPECT_GT(cold, 100) << name << " joint " << joint << " (" << where << ")";
            // Only pixels on an edge may disagree (the pixel's center against its coverage).
            EXPECT_LE(wrong, (hot + cold) / 50) << name << " joint " << joint << " (" << where << "): " << wrong
                                                 << " of " << hot + cold << " pixels picked wrong";
        }
        EXPECT_GE(shown, 4) << name << ": regions large enough on screen to test";
    }
}

TEST(PickingPixels, ClicksOnTheHumanoidPickTheJointDrawnThere) {
    checkPicksAgainstPixels(makeBuiltinCharacter("humanoid"), "humanoid");
}

TEST(PickingPixels, ClicksOnACourseModelPickTheJointDrawnThere) {
    SKIP_WITHOUT_COURSE_DATA();
    checkPicksAgainstPixels(loadCourseModel(2), "Model2");
}

}  // namespace
}  // namespace marionette
