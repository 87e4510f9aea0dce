#include "cli/model_options.hpp"

#include "core/builtin/builtin_characters.hpp"

namespace marionette::cli {

void ModelOptions::add(CLI::App& cmd, bool required) {
    std::string builtins;
    for (const auto& n : builtinCharacterNames()) builtins += (builtins.empty() ? "" : ", ") + n;
    cmd.add_option("MODEL", model,
                   "Character: a prefix P (reads P.skel, P.obj, P.attach) or a built-in name (" + builtins + ")" +
                       (required ? "" : "; default: " + builtinCharacterNames().front()));
    cmd.add_option("--skel", skel, "Skeleton file (.skel); overrides the prefix's");
    cmd.add_option("--mesh", mesh, "Bind-pose mesh (.obj); overrides the prefix's");
    cmd.add_option("--weights", weights, "Weights file (.attach); overrides the prefix's");
    cmd.add_flag("--raw-weights", rawWeights, "Keep the weights exactly as in the file (no row normalization)");
    if (required) {
        cmd.callback([this, &cmd] {
            if (model.empty() && (skel.empty() || mesh.empty() || weights.empty()))
                throw CLI::RequiredError(cmd.get_name() + ": give a MODEL, or all of --skel, --mesh and --weights");
        });
    }
}

ModelSource ModelOptions::source() const {
    ModelSource src;
    if (!model.empty()) src = ModelSource::fromArgument(model);
    else if (skel.empty() && mesh.empty() && weights.empty()) src.builtin = builtinCharacterNames().front();
    src.skel = skel;
    src.mesh = mesh;
    src.weights = weights;
    if (!src.skel.empty() || !src.mesh.empty() || !src.weights.empty()) src.builtin.clear();
    src.rawWeights = rawWeights;
    return src;
}

}  // namespace marionette::cli
