#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace marionette::render {

namespace {
constexpr float kMaxPitch = 1.55f;  // just under pi/2: the view never flips over the pole
constexpr float kRadiansPerPixel = 0.00872665f;  // half a degree
}  // namespace

Vec3 OrbitCamera::eye() const {
    const Vec3 back(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    return target + distance * back;
}

Mat4 OrbitCamera::view() const {
    // The inverse of the camera's placement: move the target to the origin, undo the turn
    // about Y, undo the tilt, then step back along the camera's z.
    const Affine v = Eigen::Translation3f(0, 0, -distance) * Eigen::AngleAxisf(pitch, Vec3::UnitX()) *
                     Eigen::AngleAxisf(-yaw, Vec3::UnitY()) * Eigen::Translation3f(-target);
    return v.matrix();
}

Mat4 OrbitCamera::projection(float aspect) const {
    const float nearPlane = std::max(distance * 0.01f, 1e-4f);
    const float farPlane = distance * 100.0f + 1.0f;
    const float f = 1.0f / std::tan(fovY * 0.5f);
    Mat4 p = Mat4::Zero();
    p(0, 0) = f / std::max(aspect, 1e-6f);
    p(1, 1) = f;
    p(2, 2) = (farPlane + nearPlane) / (nearPlane - farPlane);
    p(2, 3) = 2.0f * farPlane * nearPlane / (nearPlane - farPlane);
    p(3, 2) = -1.0f;
    return p;
}

void OrbitCamera::frame(const Bounds& bounds, float aspect) {
    target = bounds.center();
    const float radius = std::max(bounds.radius(), 1e-3f);
    // The narrower of the two fields of view must hold the bounding sphere.
    const float halfFov = 0.5f * fovY;
    const float halfFovX = std::atan(std::tan(halfFov) * std::max(aspect, 1e-6f));
    const float fitting = std::min(halfFov, halfFovX);
    distance = 1.1f * radius / std::sin(fitting);
}

void OrbitCamera::orbit(float dx, float dy) {
    yaw -= dx * kRadiansPerPixel;
    pitch = std::clamp(pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dx, float dy, const Viewport& viewport) {
    // A pixel at the target's depth spans this many world units.
    const float unitsPerPixel = 2.0f * distance * std::tan(0.5f * fovY) / float(std::max(viewport.height, 1));
    const Mat3 cameraToWorld = Mat4(view()).topLeftCorner<3, 3>().transpose();
    const Vec3 right = cameraToWorld.col(0), up = cameraToWorld.col(1);
    target += unitsPerPixel * (-dx * right + dy * up);
}

void OrbitCamera::zoom(float dy) { distance = std::max(distance * std::exp(-dy * 0.005f), 1e-4f); }

void OrbitCamera::wheel(float steps) { distance = std::max(distance * std::pow(0.9f, steps), 1e-4f); }

void OrbitCamera::drag(MouseButton button, float dx, float dy, const Viewport& viewport) {
    switch (button) {
        case MouseButton::Left: orbit(dx, dy); break;
        case MouseButton::Middle: pan(dx, dy, viewport); break;
        case MouseButton::Right: zoom(dy); break;
    }
}

}  // namespace marionette::render
