// Where an instance stands in the world: separate from the pose, so root motion (the root
// joint's translation in a pose or clip) and placement never collide.
#pragma once

#include "core/math.hpp"

namespace marionette {

struct Placement {
    Vec3 position = Vec3::Zero();
    Vec3 rotationDegrees = Vec3::Zero();  // R = Rz * Ry * Rx, in degrees, as scene files give it
    Vec3 scale = Vec3::Ones();

    // Translate(position) * R * Scale(scale): character space to world space.
    Affine matrix() const;
    bool isIdentity() const;
    friend bool operator==(const Placement&, const Placement&) = default;
};

}  // namespace marionette
