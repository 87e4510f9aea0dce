// `marionette convert IN [--anim FILE] [--clip C] OUT`: a character (and its clips) from any
// format Marionette reads to one it writes, chosen by OUT's extension (.glb, .gltf, .obj) or
// by --format (course: OUT is a prefix for OUT.skel, OUT.obj and OUT.attach). IN's own clips
// go out with it where the format holds clips (glTF); --anim adds a motion file's clips (a
// .keys, a BVH, a glTF...), carried onto the character by joint names where the file has a
// skeleton of its own, as `pose --anim` does; --clip keeps only the clip of that name.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/anim/retarget.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/number_format.hpp"

namespace marionette::cli {

namespace {

struct ConvertArgs {
    ModelOptions model;
    std::string output, format, anim, clip;
};

// The clips that go out with the character `target`: IN's own, and --anim's made for it;
// only those named --clip when it is given (from --anim's file when there is one).
std::vector<ClipPtr> clipsToWrite(const ConvertArgs& a, const Asset& in, const CharacterPtr& target) {
    std::vector<ClipPtr> own = in.clips;
    if (a.anim.empty()) {
        if (a.clip.empty()) return own;
        const int i = findClip(own, a.clip);
        if (i < 0) throw std::invalid_argument(in.source + " has no clip '" + a.clip + "'");
        return {own[std::size_t(i)]};
    }
    if (!target) throw std::invalid_argument(in.source + " has no character to put --anim's clips on");
    AssetSpec spec = AssetSpec::fromArgument(a.anim);
    spec.clipsFor = target;  // .keys lines are relative to this character's rest pose
    const Asset file = loadAsset(spec);
    if (file.clips.empty()) throw std::invalid_argument(a.anim + " has no clips");
    std::vector<ClipPtr> picked = file.clips;
    if (!a.clip.empty()) {
        const int i = findClip(file.clips, a.clip);
        if (i < 0) throw std::invalid_argument(a.anim + " has no clip '" + a.clip + "'");
        picked = {file.clips[std::size_t(i)]};
    }
    for (ClipPtr& clip : picked) {
        if (file.characters.empty()) continue;  // made for this character (a .keys file)
        RetargetReport report;
        const ClipPtr onto = clipOnto(clip, file.characters.front()->skeleton, target->skeleton, &report);
        if (onto != clip)
            std::fprintf(stderr, "marionette: note: %s's clip '%s' retargeted onto %s by joint names: %d of %d joints driven (hip height ratio %s)\n",
                         a.anim.c_str(), clip->name.c_str(), target->name.c_str(), report.drivenJoints, target->skeleton.size(),
                         shortest(report.heightRatio).c_str());
        clip = onto;
    }
    own.insert(own.end(), picked.begin(), picked.end());
    return own;
}

const AssetWriter& writerFor(const ConvertArgs& a) {
    std::string known;
    for (const AssetWriter& w : assetWriters()) {
        if (!a.format.empty() && a.format == w.id) return w;
        known += std::string(known.empty() ? "" : ", ") + w.id;
        for (const auto& e : w.extensions) known += " " + e;
    }
    if (!a.format.empty()) throw CLI::ValidationError("--format", "'" + a.format + "' is not a format Marionette writes (" + known + ")");
    const AssetWriter* w = findAssetWriter(a.output);
    if (!w)
        throw CLI::ValidationError("OUT", "'" + a.output + "': the format comes from the extension (" + known +
                                              "); for the course's three files give a prefix and --format course");
    return *w;
}

void run(const ConvertArgs& a) {
    const AssetWriter& writer = writerFor(a);
    const AssetSpec spec = a.model.spec();
    Asset asset = loadAsset(spec);
    for (const CharacterPtr& c : asset.characters) printWarnings(*c);
    // glTF holds every skin of a file, and clips; the other formats hold one skin.
    const bool holdsSeveral = std::string(writer.id) == "gltf";
    if (!holdsSeveral && (!a.anim.empty() || !a.clip.empty()))
        throw CLI::ValidationError("--anim", std::string("the ") + writer.id + " format holds no clips: write a .glb or .gltf");
    AssetWriterOptions options;
    options.character = spec.skin >= 0 ? spec.skin : (holdsSeveral ? -1 : 0);
    std::vector<std::string> notes;
    options.notes = &notes;
    const int characters = static_cast<int>(asset.characters.size());
    if (options.character >= characters && characters > 0)
        throw std::invalid_argument("--skin " + std::to_string(options.character) + ": " + asset.source + " has " +
                                    std::to_string(characters) + " skins");
    if (!holdsSeveral && characters > 1 && spec.skin < 0)
        notes.push_back(asset.source + " has " + std::to_string(characters) + " skins; wrote skin 0 (--skin N picks another)");
    if (holdsSeveral) {
        // The writer animates the character it writes first (the one --skin picks).
        const int animated = std::max(options.character, 0);
        asset.clips = clipsToWrite(a, asset, animated < characters ? asset.characters[std::size_t(animated)] : nullptr);
    }
    writer.write(asset, a.output, options);

    int joints = 0, vertices = 0, triangles = 0, written = 0;
    for (int i = 0; i < characters; ++i) {
        if (options.character >= 0 && i != options.character) continue;
        const Character& c = *asset.characters[std::size_t(i)];
        joints += c.skeleton.size();
        vertices += c.mesh.vertexCount();
        triangles += c.mesh.triangleCount();
        ++written;
    }
    std::printf("wrote %s (%s): %d character%s, %d joints, %d vertices, %d triangles", a.output.c_str(), writer.id, written,
                written == 1 ? "" : "s", joints, vertices, triangles);
    if (holdsSeveral && !asset.clips.empty()) std::printf(", %zu animation%s", asset.clips.size(), asset.clips.size() == 1 ? "" : "s");
    std::printf("\n");
    for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
}

}  // namespace

void addConvertCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("convert", "Write a character in another format: OUT.glb, OUT.gltf, OUT.obj, or the "
                                              "course's three files (a prefix and --format course)");
    auto a = std::make_shared<ConvertArgs>();
    a->model.add(*cmd);
    cmd->add_option("OUT", a->output, "Output file; its extension picks the format (a prefix with --format course)")->required();
    std::string formats;
    for (const AssetWriter& w : assetWriters()) formats += std::string(formats.empty() ? "" : "; ") + w.id + ": " + w.description;
    cmd->add_option("--format,-f", a->format, "The output format instead of OUT's extension: " + formats);
    cmd->add_option("--anim", a->anim,
                    "Add this file's clips as animations (.glb/.gltf only): a .keys, BVH or any file with clips; "
                    "retargeted by joint names when made for another skeleton");
    cmd->add_option("--clip", a->clip, "Write only this clip (of --anim's file, else of IN), by name or index");
    cmd->final_callback([a] { run(*a); });
}

}  // namespace marionette::cli
