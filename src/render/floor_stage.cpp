#include "render/floor_stage.hpp"

#include <epoxy/gl.h>

#include "core/scene/scene_bounds.hpp"


namespace marionette::render {

CasterSphere casterSphere(const Scene& scene) {
    const Bounds reach = sceneReachBounds(scene);
    return {reach.center(), 1.2f * std::max(reach.radius(), 1e-3f)};
}

FloorStage::ShadowInputs FloorStage::shadowInputs(const Scene& scene, const ViewOptions& options) {
    ShadowInputs in;
    for (const Instance& i : scene.instances) {
        if (!i.visible) continue;
        in.characters.push_back(i.characterPtr());
        in.instances.push_back(i.poseRevision());
        in.instances.push_back(reinterpret_cast<std::uintptr_t>(&options.methodFor(i)));
        const Mat4 m = i.worldMatrix().matrix();
        in.numbers.insert(in.numbers.end(), m.data(), m.data() + 16);
    }
    for (float f : {options.keyLightDirection.x(), options.keyLightDirection.y(), options.keyLightDirection.z(),
                    float(options.showMesh), float(options.showSkeleton), options.jointRadius, options.boneHalfWidth})
        in.numbers.push_back(f);
    return in;
}

bool FloorStage::ShadowInputs::sameAs(const ShadowInputs& other) const {
    if (characters.size() != other.characters.size() || instances != other.instances || numbers != other.numbers)
        return false;
    for (std::size_t k = 0; k < characters.size(); ++k)
        if (characters[k].owner_before(other.characters[k]) || other.characters[k].owner_before(characters[k]))
            return false;
    return true;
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
        ShadowInputs inputs = shadowInputs(scene, options);
        if (!inputs.sameAs(shadowsOf_) || shadowsOf_.numbers.empty()) {
            const CasterSphere casters = casterSphere(scene);
            shadows_->render(lightViewProjection(options.keyLightDirection, casters.center, casters.radius),
                             [&](const Mat4& lightMatrix) { pass(Mat4::Identity(), lightMatrix, true); });
            shadowsOf_ = std::move(inputs);
        }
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
