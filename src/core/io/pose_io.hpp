// Pose files: one line a joint in .skel order, `rx ry rz` in radians (R = Rz*Ry*Rx).
// `#` comments and blank lines are allowed; fewer lines than joints leaves the rest at
// zero; more is an error.
#pragma once

#include <string>
#include <string_view>

#include "core/pose.hpp"
#include "core/skeleton.hpp"

namespace marionette {

Pose parsePose(std::string_view text, const std::string& source, int jointCount);
Pose readPose(const std::string& path, int jointCount);

// Writes every joint's Euler angles (with its name in a comment), atomically.
void writePose(const std::string& path, const Pose& pose, const Skeleton& skeleton);

}  // namespace marionette
