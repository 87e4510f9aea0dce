// Characters made in code, so the program does something useful with no files at all.
#pragma once

#include <string>
#include <vector>

#include "core/character.hpp"

namespace marionette {

// Names accepted by makeBuiltinCharacter, the default first.
std::vector<std::string> builtinCharacterNames();
bool isBuiltinCharacter(const std::string& name);
// Throws std::invalid_argument for an unknown name.
CharacterPtr makeBuiltinCharacter(const std::string& name);

// The humanoid: 21 joints, about 1.85 units tall, feet on y = 0, facing +z, arms out.
Character makeHumanoid();

}  // namespace marionette
