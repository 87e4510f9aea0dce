// The floor's surface (internal to the renderer): a square under the scene, the size of
// the grid, fading out towards its rim like the grid's lines. It shows the characters'
// shadows (the key light's shadow map, percentage-closer filtered) and their reflection
// (FloorReflection's texture, fading with height above the floor).
#pragma once

#include "render/camera.hpp"
#include "render/floor_grid.hpp"
#include "render/floor_reflection.hpp"
#include "render/gl_program.hpp"
#include "render/shadow_map.hpp"

namespace marionette::render {

class FloorSurface {
public:
    FloorSurface();
    ~FloorSurface();
    FloorSurface(const FloorSurface&) = delete;
    FloorSurface& operator=(const FloorSurface&) = delete;

    // Blends the floor over what is drawn (the background), writing no depth. `shadows`
    // and `reflection` may be null (off). fadeHeight: the reflection has faded to 8% at
    // this height above the floor.
    void draw(const GridLayout& layout, const Mat4& viewProjection, const Viewport& viewport, const ShadowMap* shadows,
              const FloorReflection* reflection, float fadeHeight);

    Vec3 color{0.25f, 0.26f, 0.29f};  // sRGB, where neither shadow nor reflection is
    float shadowStrength = 0.62f;     // how much of the floor's light a full shadow takes
    float reflectivity = 0.65f;       // how much of a reflection right at the floor shows

private:
    GlProgram program_;
    unsigned vao_ = 0;
};

}  // namespace marionette::render
