// `marionette retarget CLIP_SOURCE MODEL [--map M] [--clip C] -o OUT.keys|OUT.glb`: a clip
// made for one skeleton (a BVH, a glTF, any file with a skeleton and clips) carried onto
// MODEL's (core/anim/retarget.hpp), written as keyframes for MODEL, or as MODEL's character
// with the clip as its glTF animation (named as the source's clip).
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/anim/joint_map.hpp"
#include "core/anim/retarget.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/number_format.hpp"

namespace marionette::cli {

namespace {

struct RetargetArgs {
    std::string source, clip, map, output;
    ModelOptions model;
};

void run(const RetargetArgs& args) {
    const std::string ext = lowerExtension(args.output);
    if (ext != ".keys" && ext != ".glb" && ext != ".gltf")
        throw CLI::ValidationError("--output", "'" + args.output + "': a retargeted clip is written as .keys, .glb or .gltf");
    const AssetWriter* writer = findAssetWriter(args.output);
    if (!writer) throw std::invalid_argument(args.output + ": this build has no " + ext + " writer");

    const Asset from = loadAsset(AssetSpec::fromArgument(args.source));
    if (from.characters.empty())
        throw std::invalid_argument(args.source + ": no skeleton of its own to retarget from (a .keys file is relative to "
                                    "the character it was made for: play it with --anim on that character)");
    if (from.clips.empty()) throw std::invalid_argument(args.source + " has no clips");
    const int index = args.clip.empty() ? 0 : findClip(from.clips, args.clip);
    if (index < 0) throw std::invalid_argument(args.source + " has no clip '" + args.clip + "'");
    const Skeleton& source = from.characters.front()->skeleton;

    const Asset model = args.model.loadAsset();
    const CharacterPtr target = pickCharacter(model, args.model.spec());
    const JointMap map = args.map.empty() ? mapJointsByName(source, target->skeleton)
                                          : readJointMap(args.map, source, target->skeleton);
    RetargetReport report;
    auto clip = std::make_shared<Clip>(retargetClip(*from.clips[index], source, target->skeleton, map, &report));

    Asset out;
    out.source = args.source;
    out.format = "retargeted";
    out.characters.push_back(target);
    out.clips.push_back(clip);
    std::vector<std::string> notes;
    AssetWriterOptions options;
    options.notes = &notes;
    writer->write(out, args.output, options);
    std::printf("retargeted '%s' from %s onto %s: %d of %d joints driven, hips '%s', hip height ratio %s -> %s\n",
                clip->name.c_str(), args.source.c_str(), target->name.c_str(), report.drivenJoints, target->skeleton.size(),
                target->skeleton.joint(report.hips).name.c_str(), shortest(report.heightRatio).c_str(), args.output.c_str());
    for (const std::string& n : notes) std::printf("note: %s\n", n.c_str());
}

}  // namespace

void addRetargetCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("retarget", "Carry a clip onto another character (rotations as world deltas from each rest pose)");
    auto args = std::make_shared<RetargetArgs>();
    cmd->add_option("CLIP_SOURCE", args->source, "The motion: a BVH, glTF or other file with a skeleton and clips")->required();
    args->model.add(*cmd);
    cmd->add_option("--clip", args->clip, "Which clip of CLIP_SOURCE, by name or index (default: the first)");
    cmd->add_option("--map", args->map,
                    "Joint map: 'SOURCE_JOINT TARGET_JOINT' a line, names or indices ('-' for no source); "
                    "joints it leaves out are matched by name (default: all by name, ignoring case and prefixes like mixamorig:)");
    cmd->add_option("-o,--output", args->output, "Output: .keys (for MODEL), or .glb/.gltf")->required();
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
