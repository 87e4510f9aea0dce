// The registry of built-in characters.
#include "core/builtin/builtin_characters.hpp"

#include <stdexcept>

namespace marionette {

std::vector<std::string> builtinCharacterNames() { return {"humanoid"}; }

bool isBuiltinCharacter(const std::string& name) {
    for (const auto& n : builtinCharacterNames())
        if (n == name) return true;
    return false;
}

CharacterPtr makeBuiltinCharacter(const std::string& name) {
    if (name == "humanoid") return std::make_shared<Character>(makeHumanoid());
    throw std::invalid_argument("no built-in character named '" + name + "'");
}

}  // namespace marionette
