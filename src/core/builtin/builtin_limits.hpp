// Joint limits the built-in characters ship with: a human's, a dog's and a desk lamp's
// range of motion, as .limits text (core/io/limits/limits_file.hpp).
#pragma once

#include <optional>
#include <string>

#include "core/ik/joint_limits.hpp"
#include "core/rig/character.hpp"

namespace marionette {

// The .limits text of a built-in character by name ("humanoid", "dog", "lamp"); empty for
// any other name.
std::string builtinLimitsText(const std::string& builtinName);
// The limits of `character` when it is one of the built-ins (made by makeBuiltinCharacter),
// nothing otherwise.
std::optional<JointLimits> builtinLimits(const Character& character);

}  // namespace marionette
