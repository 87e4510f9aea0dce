// A character whose mesh is bound in its rest pose: inverse binds that are the rest pose's
// inverses, and the rest mesh where the rest pose puts it. Files made by other tools may be
// bound in another pose (glTF's and FBX's bind matrices say where); automatic weights, and
// formats without bind matrices, need the rest binding.
#pragma once

#include "core/rig/character.hpp"

namespace marionette {

// True when every joint's inverse bind is its rest transform's inverse (within `tolerance`,
// relative to the matrices' size).
bool isBoundAtRest(const Character& c, float tolerance = 1e-5f);

// The same character when it is bound at rest; otherwise a copy whose positions are the
// rest pose's skinned vertices (linear blend, with its weights) and whose inverse binds are
// the rest pose's. The skinned rest pose is unchanged by construction.
CharacterPtr boundAtRest(const CharacterPtr& c);

}  // namespace marionette
