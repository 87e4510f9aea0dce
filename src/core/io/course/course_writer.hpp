// The course's three files from any character: PREFIX.skel, PREFIX.obj and PREFIX.attach.
//
// The course format holds joints as translations only, skinned with the inverses of the
// rest pose (no bind matrices), and has no weight column for joint 0. A character that
// needs more is brought to that form where it can be done without changing the skinned
// result, and refused with the reason where it cannot:
//   - rest rotations are baked into a translation-only rig: each joint keeps its rest
//     position, its rest rotation becomes part of the pose (a rotation R about the old
//     joint's axes is Q R Q^-1 about the world-aligned ones, Q its old rest orientation);
//   - inverse binds that are not the rest pose's are baked into the mesh when they differ
//     from it by one transform for all joints (a mesh bound in another place); otherwise
//     the character is refused;
//   - rest scales other than 1 are refused (no translation-only rig skins the same way);
//   - weights on joint 0 get a column by putting a new, unweighted joint 0 first (a
//     zero-length child of the root); every other joint moves up one index.
// Notes say what was done. Nothing is written when the character is refused.
#pragma once

#include <string>
#include <vector>

#include "core/rig/character.hpp"

namespace marionette {

// The character in the course's form, or std::invalid_argument saying why it cannot be.
Character courseCompatible(const Character& c, std::vector<std::string>& notes);

// courseCompatible, then the three files (each written atomically).
void writeCourseFiles(const Character& c, const std::string& prefix, std::vector<std::string>& notes);

// The .skel text: `tx ty tz parent [# name]`, numbers that read back exactly.
std::string formatSkel(const Skeleton& skeleton);

}  // namespace marionette
