#include "cli/psd_option.hpp"

namespace marionette::cli {

void PsdOptions::add(CLI::App& cmd) {
    cmd.add_option("--psd", path,
                   "Pose-space correctives: a .psd file of 'pose FILE.pose mesh FILE.obj' lines (paths relative to it), "
                   "blended over pose space on top of the skinning method");
}

PoseSpaceDeformerPtr PsdOptions::load(const CharacterPtr& character) const {
    if (path.empty()) return nullptr;
    return loadPoseSpaceDeformer(path, character);
}

}  // namespace marionette::cli
