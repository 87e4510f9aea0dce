// `marionette pose MODEL [--pose POSE | --anim FILE --time T] -o OUT.obj`: the skinned mesh as
// OBJ. With OUT.glb or OUT.gltf: the rig itself with the pose in its joints' node transforms
// (the inverse binds unchanged), so the pose opens in Blender or three.js.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/psd_option.hpp"
#include "core/io/format_registry.hpp"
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

// The character with `pose` as its rest transforms.
CharacterPtr withPoseAsRest(const Character& c, const Pose& pose) {
    auto out = std::make_shared<Character>(c);
    std::vector<Joint> joints = c.skeleton.joints();
    for (std::size_t j = 0; j < joints.size(); ++j) joints[j].rest = pose.local[j];
    out->skeleton = Skeleton::fromJoints(std::move(joints), c.sources.skeleton);
    return out;
}

void run(const PoseArgs& args) {
    const AssetWriter* writer = findAssetWriter(args.output);
    const bool rig = writer && std::string(writer->id) == "gltf";
    if (!rig && lowerExtension(args.output) != ".obj")
        throw CLI::ValidationError("--output", "'" + args.output + "': .obj (the skinned mesh), or .glb or .gltf (the posed rig)");
    if (rig && args.psd.given())
        throw CLI::ValidationError("--psd", "a glTF rig cannot carry pose-space correctives; write the skinned mesh as .obj");
    const Asset source = args.model.loadAsset();
    const CharacterPtr c = pickCharacter(source, args.model.spec());
    const Pose pose = args.pose.resolve(source, c);
    printWarnings(*c);
    if (rig) {
        Asset asset;
        asset.source = args.model.spec().describe();
        asset.characters.push_back(withPoseAsRest(*c, pose));
        writer->write(asset, args.output, {});
        return;
    }
    Instance instance(c);
    instance.method = &methodFromId(args.method);
    instance.setPose(pose);
    instance.setCorrectives(args.psd.load(c));
    writeObj(args.output, instance.positions(), c->mesh.triangles,
             "marionette pose of " + c->name + args.pose.describe() + args.psd.describe());
}
}  // namespace

void addPoseCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("pose", "Pose a character and write the skinned mesh as OBJ, or the posed rig as glTF");
    auto args = std::make_shared<PoseArgs>();
    args->model.add(*cmd);
    args->pose.add(*cmd);
    addMethodOption(*cmd, args->method);
    args->psd.add(*cmd);
    cmd->add_option("-o,--output", args->output,
                    "Output: .obj (the skinned mesh), or .glb/.gltf (the rig with the pose in its node transforms)")
        ->required();
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
