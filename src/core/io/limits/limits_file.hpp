// .limits files: how far each joint may turn, one line a joint.
//
//     JOINT xmin xmax ymin ymax zmin zmax        Euler ranges, degrees
//     JOINT cone SWING twist TMIN TMAX           a swing cone and a twist range, degrees
//
// JOINT is a joint's name or its index (a name wins where both could be meant). Euler
// angles are the sliders' (R = Rz*Ry*Rx on top of the rest rotation); each range has
// min <= max within [-360, 360], and min = max locks the axis. SWING is the cone's half
// angle in [0, 180]; the twist, about the bone, lies within [-180, 180]. `#` starts a
// comment; joints not named are free; a joint named twice is an error.
#pragma once

#include <string>
#include <string_view>

#include "core/ik/joint_limits.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

JointLimits parseLimits(std::string_view text, const std::string& source, const Skeleton& skeleton);
JointLimits readLimits(const std::string& path, const Skeleton& skeleton);

// One line per limited joint in joint order, by name where the name is one word that reads
// back as that joint, else by index; numbers in the shortest form that reads back exactly.
std::string formatLimits(const JointLimits& limits, const Skeleton& skeleton);
void writeLimits(const std::string& path, const JointLimits& limits, const Skeleton& skeleton);

}  // namespace marionette
