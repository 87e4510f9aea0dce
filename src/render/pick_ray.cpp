#include "render/pick_ray.hpp"

namespace marionette::render {

Ray pixelRay(const OrbitCamera& camera, const Viewport& viewport, float x, float y) {
    const Mat4 inverse = (camera.projection(viewport.aspect()) * camera.view()).inverse();
    const float nx = 2.0f * x / float(viewport.width) - 1.0f, ny = 1.0f - 2.0f * y / float(viewport.height);
    const Vec4 near = inverse * Vec4(nx, ny, -1.0f, 1.0f), far = inverse * Vec4(nx, ny, 1.0f, 1.0f);
    const Vec3 a = near.head<3>() / near.w(), b = far.head<3>() / far.w();
    return {a, b - a};
}

Vec3 projectToPixel(const OrbitCamera& camera, const Viewport& viewport, const Vec3& world) {
    const Vec4 clip = camera.projection(viewport.aspect()) * camera.view() * world.homogeneous();
    if (clip.w() <= 0) return {0, 0, 2};
    const Vec3 ndc = clip.head<3>() / clip.w();
    return {(ndc.x() * 0.5f + 0.5f) * float(viewport.width), (0.5f - ndc.y() * 0.5f) * float(viewport.height), ndc.z()};
}

}  // namespace marionette::render
