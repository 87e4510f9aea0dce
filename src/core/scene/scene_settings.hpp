// What a scene holds beyond its instances: the view it opens with, its key light, and its
// floor, on which the characters cast shadows and may be mirrored. Scene files store these
// (core/io/scene/); the renderer draws them (render/view_options.hpp takes them over).
#pragma once

#include <optional>

#include "core/math.hpp"

namespace marionette {

// The camera a scene opens with, in the terms of `render --camera`: an orbit about
// `target`, angles in degrees. Whatever is unset is chosen by whoever shows the scene
// (the default angles; a distance and target that frame the scene).
struct SceneCamera {
    std::optional<float> yawDegrees;    // about +Y; 0 looks along -Z
    std::optional<float> pitchDegrees;  // above the horizontal plane
    std::optional<float> distance;      // from the target, in scene units (> 0)
    std::optional<Vec3> target;         // the point looked at

    bool empty() const { return !yawDegrees && !pitchDegrees && !distance && !target; }
    friend bool operator==(const SceneCamera&, const SceneCamera&) = default;
};

// The direction the key light shines in (world space, pointing away from the light): from
// above, to the right of and in front of a character that faces +Z.
inline Vec3 defaultLightDirection() { return Vec3(-0.4f, -1.0f, -0.3f); }

struct SceneSettings {
    SceneCamera camera;
    // One directional key light (plus ambient): the direction it shines in, world space,
    // not necessarily unit length but never zero. Shadows follow it.
    Vec3 lightDirection = defaultLightDirection();
    bool floor = true;        // a floor under the scene's lowest point
    bool shadows = true;      // the characters cast shadows on the floor
    bool reflection = false;  // the floor mirrors the characters, fading with height

    friend bool operator==(const SceneSettings&, const SceneSettings&) = default;
};

}  // namespace marionette
