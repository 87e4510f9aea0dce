// `marionette pose MODEL --pose POSE -o OUT.obj`: the skinned mesh as OBJ.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/io/obj_writer.hpp"
#include "core/io/pose_io.hpp"
#include "core/posed_character.hpp"

namespace marionette::cli {

namespace {
struct PoseArgs {
    ModelOptions model;
    std::string pose;
    std::string output;
};
}  // namespace

void addPoseCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("pose", "Pose a character and write the skinned mesh as OBJ");
    auto args = std::make_shared<PoseArgs>();
    args->model.add(*cmd);
    cmd->add_option("--pose,-p", args->pose, "Pose file: one 'rx ry rz' line per joint, radians (default: bind pose)");
    cmd->add_option("-o,--output", args->output, "Output .obj")->required();
    cmd->final_callback([args] {
        const CharacterPtr c = args->model.load();
        PosedCharacter posed(c);
        if (!args->pose.empty()) posed.setPose(readPose(args->pose, c->skeleton.size()));
        for (const auto& w : c->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
        writeObj(args->output, posed.positions(), c->mesh.triangles,
                 "marionette pose of " + c->name + (args->pose.empty() ? "" : " with " + args->pose));
    });
}

}  // namespace marionette::cli
