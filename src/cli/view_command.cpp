// `marionette view [MODEL...]` and the bare form `marionette [MODEL...]` (the assignment's
// `a2 data/Model1`): open the interactive viewer. With no MODEL, the built-in humanoid;
// several MODELs stand side by side; a scene file (S.scene) opens as its scene.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "app/gl_window.hpp"
#include "app/viewer.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/model_options.hpp"
#include "cli/scene_source.hpp"
#include "cli/option_values.hpp"
#include "cli/psd_option.hpp"
#include "core/io/format_registry.hpp"

namespace marionette::cli {

namespace {

struct ViewArgs {
    SceneSource source;  // MODEL [MORE...] or S.scene, --pose, --method, --shadows, --reflection, --light
    PsdOptions psd;      // --psd FILE: correctives on the one MODEL's instance, over its --method
    std::string size = "1280x800";
};

void runView(const ViewArgs& args) {
    app::ViewerOptions options;
    const ImageSize size = imageSizeOf(args.size);
    options.width = size.width;
    options.height = size.height;
    options.sourceLabel = args.source.describe();
    // Load before opening a window: a bad file is a `file:line: what` on stderr and exit 1.
    // A --pose file is the exception: the viewer loads it, and says in the window if it is bad.
    SceneSource source = args.source;
    if (source.pose.given() && isSceneFile(source.model.model))
        throw CLI::ValidationError("--pose", "a scene file gives its instances' poses itself");
    options.posePath = source.pose.pose;
    source.pose.pose.clear();
    AssetCache cache;
    if (args.psd.given() && (isSceneFile(source.model.model) || !source.moreModels.empty()))
        throw CLI::ValidationError("--psd", "--psd is for one MODEL, not for several or a scene file");
    Scene scene = source.load(cache);
    // As in pose and render: a bad .psd file is its `file:line: what` before any window opens.
    if (args.psd.given()) scene.instances[0].setCorrectives(args.psd.load(scene.instances[0].characterPtr()));
    // What it plays: --anim (or --clip) if given, else MODEL's own motion (a BVH's), if any.
    options.clip = source.clip(cache);
    options.time = source.pose.time;
    try {
        app::runViewer(std::move(scene), options);
    } catch (const app::NoDisplayError& e) {
        throw std::runtime_error(std::string("view: ") + e.what() +
                                 "\nThere is no display to show the viewer on. To get a picture without one, use\n"
                                 "    marionette render MODEL -o picture.png     (see marionette render --help)");
    }
}

// `marionette frobnicate`: a word that is neither a subcommand nor anything a model can be
// (no file, no course prefix, no built-in). A path (with a '/') stays a model, whose error
// says which file is missing.
void refuseUnknownWord(const CLI::App& app, const std::string& word) {
    if (word.empty() || word.find('/') != std::string::npos || std::filesystem::exists(word)) return;
    if (findAssetFormat(AssetSpec::fromArgument(word))) return;
    std::string commands, models;
    for (const CLI::App* sub : app.get_subcommands({})) commands += (commands.empty() ? "" : ", ") + sub->get_name();
    for (const AssetFormat& f : assetFormats()) models += std::string("\n  ") + f.description;
    throw UsageError("no such subcommand or model '" + word + "'\nsubcommands: " + commands +
                     "\nmodels:" + models + "\nRun 'marionette --help' for more.");
}

void addViewOptions(CLI::App& cmd, ViewArgs& args) {
    args.source.add(cmd, false);
    args.psd.add(cmd);
    cmd.add_option("--size", args.size, "Window size WIDTHxHEIGHT")
        ->capture_default_str()
        ->check(imageSizeValidator({200, 150}, 16384));
}

}  // namespace

void addViewerCommands(CLI::App& app) {
    auto viewArgs = std::make_shared<ViewArgs>();
    auto* view = app.add_subcommand("view", "Open the viewer: pose the character with sliders, orbit with the mouse");
    addViewOptions(*view, *viewArgs);
    view->final_callback([viewArgs] { runView(*viewArgs); });

    // The bare form: MODEL and the view options on the top level, used when no subcommand is given.
    auto bareArgs = std::make_shared<ViewArgs>();
    addViewOptions(app, *bareArgs);
    app.final_callback([&app, bareArgs] {
        if (!app.get_subcommands().empty()) return;
        refuseUnknownWord(app, bareArgs->source.model.model);
        runView(*bareArgs);
    });
}

}  // namespace marionette::cli
