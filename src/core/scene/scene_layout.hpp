// Arranging instances: `marionette MODEL1 MODEL2 ...` opens its models side by side.
#pragma once

#include "core/scene/scene.hpp"

namespace marionette {

// Puts the instances in a row along +X in their order, each one's rest bounds a gap apart
// (a quarter of their mean width), the row centered on x = 0, every one's center on z = 0
// and every one standing on the lowest of their floors. Only the placements' positions
// change: rotation and scale stay, and their bounds are taken with them.
void arrangeSideBySide(Scene& scene);

}  // namespace marionette
