// The registry of built-in characters.
#include "core/builtin/builtin_characters.hpp"

#include <stdexcept>

namespace marionette {

std::vector<std::string> builtinCharacterNames() { return {"humanoid", "dog", "lamp"}; }

bool isBuiltinCharacter(const std::string& name) {
    for (const auto& n : builtinCharacterNames())
        if (n == name) return true;
    return false;
}

CharacterPtr makeBuiltinCharacter(const std::string& name) {
    if (name == "humanoid") return std::make_shared<Character>(makeHumanoid());
    if (name == "dog") return std::make_shared<Character>(makeQuadruped());
    if (name == "lamp") return std::make_shared<Character>(makeDeskLamp());
    throw std::invalid_argument("no built-in character named '" + name + "'");
}

}  // namespace marionette
