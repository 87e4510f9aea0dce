// `marionette pose MODEL [--pose POSE | --anim FILE --time T] -o OUT.obj`: the skinned mesh as OBJ.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/psd_option.hpp"
#include "core/io/obj/obj_writer.hpp"
#include "core/scene/instance.hpp"

namespace marionette::cli {

namespace {
struct PoseArgs {
    ModelOptions model;
    PoseOptions pose;
    PsdOptions psd;
    std::string method;
    std::string output;
};
}  // namespace

void addPoseCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("pose", "Pose a character and write the skinned mesh as OBJ");
    auto args = std::make_shared<PoseArgs>();
    args->model.add(*cmd);
    args->pose.add(*cmd);
    addMethodOption(*cmd, args->method);
    args->psd.add(*cmd);
    cmd->add_option("-o,--output", args->output, "Output .obj")->required();
    cmd->final_callback([args] {
        const Asset asset = args->model.loadAsset();
        const CharacterPtr c = pickCharacter(asset, args->model.spec());
        Instance instance(c);
        instance.method = &methodFromId(args->method);
        instance.setPose(args->pose.resolve(asset, c));
        instance.setCorrectives(args->psd.load(c));
        printWarnings(*c);
        writeObj(args->output, instance.positions(), c->mesh.triangles,
                 "marionette pose of " + c->name + args->pose.describe() + args->psd.describe());
    });
}

}  // namespace marionette::cli
