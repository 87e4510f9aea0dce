// Pose-space deformation example files (.psd): which sculpted examples correct a rig.
//
//     # comments and blank lines are fine
//     pose bend.pose mesh bend.obj        one example: a pose file and its target mesh
//     pose twist.pose mesh twist.obj
//     joints lElbow lWrist                optional: the joints (names or indices) whose
//                                         rotations span the pose space; by default, the
//                                         joints whose rotations differ among the examples
//
// Paths are relative to the .psd file's folder (absolute ones are kept) and may not hold
// spaces. A target mesh is an OBJ with the character's vertices in the rest mesh's order.
// Errors are `file.psd:line: what`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace marionette {

struct PsdFileExample {
    std::string pose, mesh;  // resolved against the .psd file's folder
    int line = 0;            // where it was given, for messages
};

struct PsdFile {
    std::string source;  // the .psd file, for messages
    std::vector<PsdFileExample> examples;
    std::vector<std::string> joints;  // as written (names or indices); empty: chosen from the examples
    int jointsLine = 0;
};

// `folder` resolves relative paths ("" leaves them as written). Throws InputError.
PsdFile parsePsd(std::string_view text, const std::string& source, const std::string& folder);
PsdFile readPsd(const std::string& path);

// The text of a .psd file for `file` (paths written as given), for the viewer's "save".
std::string formatPsd(const PsdFile& file);

}  // namespace marionette
