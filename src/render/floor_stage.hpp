// The floor and what shows on it (internal to the renderer), drawn after the background
// and before the scene: the key light's shadow map and the floor's mirror image are each
// rendered first, as a pass over the scene that the renderer draws for them, then the
// floor's surface and its grid go over the background.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/camera.hpp"
#include "render/floor_grid.hpp"
#include "render/floor_reflection.hpp"
#include "render/floor_surface.hpp"
#include "render/shadow_map.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

// Draws the scene's visible instances from (view, projection) into whatever framebuffer
// is bound; depthOnly: for the shadow map, only depth matters.
using ScenePass = std::function<void(const Mat4& view, const Mat4& projection, bool depthOnly)>;

// A sphere that holds every visible caster in its current pose: the rest bounds and the
// posed joints (sceneReachBounds), with a margin for flesh around the joints. Cheap (no
// skinning), so GPU skinning stays on the GPU.
struct CasterSphere {
    Vec3 center;
    float radius;
};
CasterSphere casterSphere(const Scene& scene);

class FloorStage {
public:
    // restBounds: the scene's rest bounds (the floor lies at their lowest point, steady
    // while the characters move). Leaves viewport and scissor set to `viewport`.
    void draw(const Scene& scene, const Bounds& restBounds, const Vec3& eye, const Mat4& view, const Mat4& projection,
              const Viewport& viewport, const ViewOptions& options, GlProgram& lines, const ScenePass& pass);

private:
    // What the shadow map was made from: it is drawn again only when one of these changed
    // (a pose, a placement, the light ...), not when only the camera moved.
    struct ShadowInputs {
        // Weak: a character that died keeps its control block, so a new one can never pass
        // for it by landing at the same address.
        std::vector<std::weak_ptr<const Character>> characters;  // per visible instance
        std::vector<std::uint64_t> instances;  // per visible instance: pose revision, method
        std::vector<float> numbers;            // placements, the light, what is shown
        bool sameAs(const ShadowInputs& other) const;
    };
    static ShadowInputs shadowInputs(const Scene& scene, const ViewOptions& options);

    FloorGrid grid_;
    FloorSurface surface_;
    std::unique_ptr<ShadowMap> shadows_;            // made on first use
    ShadowInputs shadowsOf_;
    std::unique_ptr<FloorReflection> reflection_;  // likewise
};

}  // namespace marionette::render
