#include "cli/model_options.hpp"

#include <cstdio>

#include "core/builtin/builtin_characters.hpp"
#include "core/io/format_registry.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette::cli {

void ModelOptions::add(CLI::App& cmd, bool required) {
    std::string formats;
    for (const AssetFormat& f : assetFormats()) formats += std::string(formats.empty() ? "" : "; ") + f.description;
    cmd.add_option("MODEL", model,
                   "Character: " + formats + (required ? "" : " (default: " + builtinCharacterNames().front() + ")"));
    cmd.add_option("--skel", skel, "Skeleton file (.skel); overrides the prefix's (alone: a skeleton without a mesh)");
    cmd.add_option("--mesh", mesh, "Rest mesh (.obj); overrides the prefix's");
    cmd.add_option("--weights", weights, "Weights file (.attach); overrides the prefix's");
    cmd.add_option("--skin", skin, "Which skin, where a file has several (0, 1, ...; default: the first)")
        ->check(CLI::NonNegativeNumber);
    cmd.add_flag("--raw-weights", rawWeights, "Keep the weights exactly as in the file (no row normalization)");
    if (required) {
        // On parse completion: the command's own final_callback (its run) would replace a callback().
        cmd.parse_complete_callback([this, &cmd] {
            if (model.empty() && skel.empty())
                throw CLI::RequiredError(cmd.get_name() + ": give a MODEL, or --skel (with --mesh and --weights)");
        });
    }
}

AssetSpec ModelOptions::spec() const {
    AssetSpec s;
    s.model = model;
    if (model.empty() && skel.empty() && mesh.empty() && weights.empty()) s.model = builtinCharacterNames().front();
    s.skel = skel;
    s.mesh = mesh;
    s.weights = weights;
    s.rawWeights = rawWeights;
    s.skin = skin;
    return s;
}

CLI::Option* addMethodOption(CLI::App& cmd, std::string& id, const std::string& what) {
    std::string help = what + ":";
    for (const SkinningMethod* m : skinningMethods()) help += std::string(" ") + m->id + " (" + m->summary + ");";
    help.pop_back();
    if (id.empty()) id = defaultSkinningMethod().id;
    return cmd.add_option("--method,-m", id, help)->check(CLI::IsMember(skinningMethodIds()))->capture_default_str();
}

const SkinningMethod& methodFromId(const std::string& id) {
    const SkinningMethod* m = findSkinningMethod(id);
    if (!m) throw CLI::ValidationError("--method", "'" + id + "' is not a skinning method");
    return *m;
}

int jointFromArgument(const Skeleton& skeleton, const std::string& text, const std::string& option) {
    const int byName = skeleton.find(text);
    if (byName >= 0) return byName;
    std::size_t used = 0;
    int index = -1;
    try {
        index = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || index < 0 || index >= skeleton.size())
        throw CLI::ValidationError(option, "no joint '" + text + "' (a name or an index 0.." +
                                               std::to_string(skeleton.size() - 1) + ")");
    return index;
}

void printWarnings(const Character& character) {
    for (const auto& w : character.warnings) std::fprintf(stderr, "marionette: warning: %s\n", w.c_str());
}

}  // namespace marionette::cli
