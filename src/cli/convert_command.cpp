// `marionette convert IN OUT`: a character (and its clips) from any format Marionette reads
// to one it writes, chosen by OUT's extension (.glb, .gltf, .obj) or by --format (course:
// OUT is a prefix for OUT.skel, OUT.obj and OUT.attach).
#include <cstdio>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/io/format_registry.hpp"

namespace marionette::cli {

namespace {

struct ConvertArgs {
    ModelOptions model;
    std::string output, format;
};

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
    const Asset asset = loadAsset(spec);
    for (const CharacterPtr& c : asset.characters) printWarnings(*c);
    // glTF holds every skin of a file; the other formats hold one.
    const bool holdsSeveral = std::string(writer.id) == "gltf";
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
    cmd->final_callback([a] { run(*a); });
}

}  // namespace marionette::cli
