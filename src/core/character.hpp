// A character: skeleton, bind-pose mesh and weights. Immutable after load and shared
// (std::shared_ptr<const Character>) by every instance that poses it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/skeleton.hpp"
#include "core/skin_weights.hpp"

namespace marionette {

struct Character {
    std::string name;
    Skeleton skeleton;
    Mesh mesh;
    SkinWeights weights;         // normalized (unless loaded with raw weights), one row per vertex
    std::vector<std::string> warnings;  // things the user should hear about (e.g. vertices with no weight)
};

using CharacterPtr = std::shared_ptr<const Character>;

// Checks that the parts fit together (one weight row per vertex, joint indices in range);
// throws InputError naming `source` when they do not.
void validateCharacter(const Character& c, const std::string& source);

}  // namespace marionette
