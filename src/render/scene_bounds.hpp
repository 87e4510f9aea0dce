// Where a scene is: the bounds of posed characters, and the floor they stand on.
#pragma once

#include <vector>

#include "core/mesh.hpp"
#include "core/posed_character.hpp"

namespace marionette::render {

// The bind pose's bounds of a character (its mesh, or its joints when it has no mesh),
// moved by the pose's rootOffset: steady while the user poses, so the floor stays put.
Bounds restBounds(PosedCharacter& character);
// The union of restBounds over the characters.
Bounds sceneBounds(const std::vector<PosedCharacter*>& characters);
// The bounds of the current skinned mesh and joints: what "frame the character" frames.
Bounds posedBounds(PosedCharacter& character);

}  // namespace marionette::render
