// The floor's mirror image (internal to the renderer): the scene drawn mirrored in the
// floor plane into a texture of the viewport's size (render to texture), with the near
// plane tilted onto the floor so nothing below it is mirrored up. The floor samples it
// where it is seen and fades it with the mirrored point's height above the floor
// (floor_surface.cpp), which it gets back from the pass's depth.
#pragma once

#include <functional>

#include "core/math.hpp"
#include "render/camera.hpp"

namespace marionette::render {

// The reflection in the plane y = height.
Mat4 mirrorAcross(float height);
// `projection` with its near plane moved onto `plane` (a, b, c, d: ax + by + cz + d >= 0
// is kept), given in the view space of that projection: an oblique near plane (Lengyel),
// which clips at the plane without a clip distance in the shaders.
Mat4 obliqueProjection(const Mat4& projection, const Vec4& viewPlane);

class FloorReflection {
public:
    FloorReflection() = default;
    ~FloorReflection();
    FloorReflection(const FloorReflection&) = delete;
    FloorReflection& operator=(const FloorReflection&) = delete;

    // Draws the mirror image for a camera (view, projection) into its viewport-sized
    // textures: drawScene(mirroredView, clippedProjection) draws what is reflected. Gives
    // the caller's draw framebuffer back; the caller restores viewport and scissor.
    void render(const Viewport& viewport, const Mat4& view, const Mat4& projection, float height,
                const std::function<void(const Mat4&, const Mat4&)>& drawScene);

    unsigned colorTexture() const { return color_; }  // RGBA; alpha 0 where nothing is mirrored
    unsigned depthTexture() const { return depth_; }
    // The pass's clip space to the world below the floor: a depth sample back to the
    // mirrored point, whose distance to the floor fades the reflection.
    const Mat4& clipToMirroredWorld() const { return clipToWorld_; }

private:
    void resize(int width, int height);
    int width_ = 0, height_ = 0;
    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0;
    Mat4 clipToWorld_ = Mat4::Identity();
};

}  // namespace marionette::render
