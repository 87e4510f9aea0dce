#include "render/floor_stage.hpp"

#include <epoxy/gl.h>

#include "core/scene/scene_bounds.hpp"

namespace marionette::render {

CasterSphere casterSphere(const Scene& scene) {
    Bounds all = sceneRestBounds(scene);
    for (const Instance& i : scene.instances) {
        if (!i.visible) continue;
        const Affine placed = i.worldMatrix();
        for (const Affine& joint : i.jointWorld()) {
            const Vec3 p = placed * joint.translation();
            all.min = all.min.cwiseMin(p);
            all.max = all.max.cwiseMax(p);
        }
    }
    return {all.center(), 1.2f * std::max(all.radius(), 1e-3f)};
}

void FloorStage::draw(const Scene& scene, const Bounds& restBounds, const Vec3& eye, const Mat4& view,
                      const Mat4& projection, const Viewport& viewport, const ViewOptions& options, GlProgram& lines,
                      const ScenePass& pass) {
    const GridLayout layout = gridLayoutFor(restBounds);
    const bool shadows = options.showShadows && options.keyLightDirection.squaredNorm() > 0;
    // From below the floor there is nothing to see in it.
    const bool reflection = options.showReflection && eye.y() > layout.height;
    if (shadows) {
        if (!shadows_) shadows_ = std::make_unique<ShadowMap>();
        const CasterSphere casters = casterSphere(scene);
        shadows_->render(lightViewProjection(options.keyLightDirection, casters.center, casters.radius),
                         [&](const Mat4& lightMatrix) { pass(Mat4::Identity(), lightMatrix, true); });
    }
    if (reflection) {
        if (!reflection_) reflection_ = std::make_unique<FloorReflection>();
        reflection_->render(viewport, view, projection, layout.height,
                            [&](const Mat4& mirroredView, const Mat4& clipped) { pass(mirroredView, clipped, false); });
    }
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);

    const Mat4 viewProjection = projection * view;
    surface_.draw(layout, viewProjection, viewport, shadows ? shadows_.get() : nullptr,
                  reflection ? reflection_.get() : nullptr, restBounds.max.y() - restBounds.min.y());
    grid_.draw(lines, restBounds, viewProjection);
}

}  // namespace marionette::render
