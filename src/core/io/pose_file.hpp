// Pose files, version 2: one line a joint, in the skeleton's joint order,
//
//     rx ry rz [t X Y Z] [s X Y Z]
//
// rx ry rz: radians, R = Rz*Ry*Rx, applied on top of the joint's rest rotation (none for a
// .skel joint). t: the joint's local translation, absolute, replacing the rest translation.
// s: its local scale. Local = Translate(t) * R_rest * R * Scale(s). `#` comments and blank
// lines are allowed; fewer lines than joints leave the rest at their rest transforms; more
// is an error. A version-1 file (angles only) reads exactly as before.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/io/text_scanner.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

Pose parsePose(std::string_view text, const std::string& source, const Skeleton& skeleton);
Pose readPose(const std::string& path, const Skeleton& skeleton);

// One line's fields as `joint`'s local transform: the angles on top of its rest rotation,
// t and s replacing its rest translation and scale. `given` (optional) says which of t and
// s the line has. Errors name the scanner's current line. Shared with .keys files, whose
// joint lines are pose lines.
struct PoseLineParts {
    Vec3 euler = Vec3::Zero();
    bool translation = false, scale = false;
};
Transform parsePoseLine(const TextScanner& in, const std::vector<std::string_view>& fields, const Joint& joint,
                        PoseLineParts* given = nullptr);
// The line for `local` on `joint` (no end of line): the angles nearest `hint` (returned in
// `angles` when given), t and s where they differ from the rest.
void appendPoseLine(std::string& out, const Transform& local, const Joint& joint, const Vec3& hint = Vec3::Zero(),
                    Vec3* angles = nullptr);

// One line a joint, with its index and name in a comment; `t` and `s` only where the joint
// differs from its rest, every number in the shortest form that reads back exactly.
std::string formatPose(const Pose& pose, const Skeleton& skeleton);
// formatPose, written atomically.
void writePose(const std::string& path, const Pose& pose, const Skeleton& skeleton);

}  // namespace marionette
