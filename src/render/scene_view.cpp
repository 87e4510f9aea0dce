#include "render/scene_view.hpp"

#include <algorithm>
#include <cmath>

#include "core/scene/scene_bounds.hpp"

namespace marionette::render {

void applySceneSettings(const SceneSettings& settings, ViewOptions& options) {
    options.showFloor = settings.floor;
    options.showShadows = settings.shadows;
    options.showReflection = settings.reflection;
    options.keyLightDirection = settings.lightDirection;
}

void setCameraAngles(OrbitCamera& camera, float yawDegrees, float pitchDegrees) {
    constexpr float kRadians = 3.14159265358979f / 180.0f;
    camera.yaw = yawDegrees * kRadians;
    camera.pitch = std::clamp(pitchDegrees, -89.0f, 89.0f) * kRadians;
}

// The nearest distance from which every corner of `bounds` is inside the view, with a
// little margin: a row of characters fills a wide picture, where fitting the bounding
// sphere (OrbitCamera::frame) would leave it small in the middle.
float fittingDistance(const OrbitCamera& camera, const Bounds& bounds, float aspect) {
    const Mat3 toCamera = camera.view().topLeftCorner<3, 3>();
    const float tanY = std::tan(0.5f * camera.fovY) / 1.12f;
    const float tanX = tanY * std::max(aspect, 1e-6f);
    float distance = 1e-3f;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p(corner & 1 ? bounds.max.x() : bounds.min.x(), corner & 2 ? bounds.max.y() : bounds.min.y(),
                     corner & 4 ? bounds.max.z() : bounds.min.z());
        const Vec3 q = toCamera * (p - camera.target);  // the eye looks along -z, from +distance
        distance = std::max({distance, q.z() + std::abs(q.x()) / tanX, q.z() + std::abs(q.y()) / tanY});
    }
    return distance;
}

OrbitCamera sceneCamera(const Scene& scene, float aspect) {
    const SceneCamera& c = scene.settings.camera;
    OrbitCamera camera;
    setCameraAngles(camera, c.yawDegrees.value_or(kDefaultYawDegrees), c.pitchDegrees.value_or(kDefaultPitchDegrees));
    const Bounds bounds = sceneReachBounds(scene);
    camera.target = c.target.value_or(bounds.center());
    if (c.distance) camera.distance = *c.distance;
    else if (bounds.radius() > 1e-6f) camera.distance = fittingDistance(camera, bounds, aspect);
    return camera;
}

void applySceneCamera(const SceneCamera& c, OrbitCamera& out) {
    constexpr float kDegrees = 180.0f / 3.14159265358979f;
    setCameraAngles(out, c.yawDegrees.value_or(out.yaw * kDegrees), c.pitchDegrees.value_or(out.pitch * kDegrees));
    if (c.distance) out.distance = *c.distance;
    if (c.target) out.target = *c.target;
}

SceneCamera sceneCameraOf(const OrbitCamera& camera) {
    constexpr float kDegrees = 180.0f / 3.14159265358979f;
    return {camera.yaw * kDegrees, camera.pitch * kDegrees, camera.distance, camera.target};
}

}  // namespace marionette::render
