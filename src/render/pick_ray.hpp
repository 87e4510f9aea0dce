// The ray under a pixel: what picking (core/scene/picking.hpp) needs from the camera. The
// inverse of the renderer's projection, so a ray through a pixel meets exactly what the
// renderer drew there.
#pragma once

#include "core/scene/picking.hpp"
#include "render/camera.hpp"

namespace marionette::render {

// The world-space ray from the eye through (x, y), in pixels from the viewport's top left
// corner (y down, as windows report the mouse); a pixel's center is (i + 0.5, j + 0.5).
// It starts on the near plane; its direction reaches the far plane.
Ray pixelRay(const OrbitCamera& camera, const Viewport& viewport, float x, float y);

// Where a world point lands in the viewport, in the same pixels; z is its depth in [-1, 1]
// (behind the eye when the point's w is not positive: then z > 1).
Vec3 projectToPixel(const OrbitCamera& camera, const Viewport& viewport, const Vec3& world);

}  // namespace marionette::render
