// The key light's shadow map (internal to the renderer): the depth of every shadow caster
// as the light sees it, over an orthographic box that holds them all. The floor looks its
// points up in it with percentage-closer filtering (floor_surface.cpp): many
// depth-compared, bilinearly filtered taps, so shadow edges come out soft.
#pragma once

#include <functional>

#include "core/math.hpp"

namespace marionette::render {

// World to the light's clip space: an orthographic view along `direction` (the way the
// light shines) of the sphere (center, radius) that holds the casters, with room behind
// them for the floor.
Mat4 lightViewProjection(const Vec3& direction, const Vec3& center, float radius);

class ShadowMap {
public:
    explicit ShadowMap(int size = 2048);
    ~ShadowMap();
    ShadowMap(const ShadowMap&) = delete;
    ShadowMap& operator=(const ShadowMap&) = delete;

    // Clears the map and calls drawCasters(lightViewProjection) into it (depth only), then
    // gives the caller's draw framebuffer back; the caller restores viewport and scissor.
    void render(const Mat4& lightViewProjection, const std::function<void(const Mat4&)>& drawCasters);

    // A depth texture with comparison on (for sampler2DShadow), and the matrix it was made with.
    unsigned texture() const { return texture_; }
    const Mat4& matrix() const { return matrix_; }
    int size() const { return size_; }

private:
    int size_;
    unsigned framebuffer_ = 0, texture_ = 0;
    Mat4 matrix_ = Mat4::Identity();
};

}  // namespace marionette::render
