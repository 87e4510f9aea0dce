// Which source joint drives each target joint when a clip moves to another skeleton.
//
// By name, automatically: names match ignoring case, a namespace prefix up to the last ':'
// or '|' ("mixamorig:LeftArm", "Armature|Hips"), and the separators ' ', '_', '-', '.'
// ("Left_Arm" = "leftarm"). A map file overrides that, one pair a line:
//
//     # SOURCE_JOINT TARGET_JOINT, each by name or index
//     LeftUpLeg  l_hip
//     RightUpLeg 7
//     -          r_toe        <- '-': the target joint is driven by nothing (stays at rest)
//
// and the joints it does not name are still matched by name. Errors are `file:line: what`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/rig/skeleton.hpp"

namespace marionette {

struct JointMap {
    std::vector<int> sourceOf;  // one per target joint: its source joint, or -1 (driven by nothing)

    int mappedCount() const;
};

// "mixamorig:Left_Arm" -> "leftarm".
std::string normalizedJointName(std::string_view name);

JointMap mapJointsByName(const Skeleton& source, const Skeleton& target);

// The map file's pairs, then names for the target joints it leaves out.
JointMap parseJointMap(std::string_view text, const std::string& file, const Skeleton& source, const Skeleton& target);
JointMap readJointMap(const std::string& path, const Skeleton& source, const Skeleton& target);

}  // namespace marionette
