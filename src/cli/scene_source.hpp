// What `render` and `view` draw, resolved in one place: MODEL as one character (with
// --pose and --method), several MODELs side by side (spaced by their bounding boxes), or a
// scene file (MODEL ending in .scene) with its instances, camera, light and floor. And
// the switches that turn the floor's shadows and reflection on or off over a scene's own.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/model_options.hpp"
#include "core/io/asset_cache.hpp"
#include "core/scene/scene.hpp"

namespace marionette::cli {

// True for a MODEL that names a scene file.
bool isSceneFile(const std::string& model);

struct SceneSource {
    ModelOptions model;
    PoseOptions pose;
    std::string method;
    std::vector<std::string> moreModels;  // MODEL2 ...: beside MODEL
    bool shadows = false, noShadows = false, reflection = false, noReflection = false;
    std::string light;  // --light X,Y,Z: the way the key light shines
    // A video: the first MODEL plays --anim's clip from its start, so load() poses nothing
    // from it (no --time needed); the caller sets Instance::animation. A scene file's
    // instances keep their own clips, posed frame by frame by the caller.
    bool playsClip = false;

    // MODEL [MODEL2 ...], the model options, --pose, --method, the floor switches and --light.
    // required: as ModelOptions::add.
    void add(CLI::App& cmd, bool required = true);

    // Loads the scene: one instance per MODEL (the first posed by --pose), or the scene
    // file's, every model once through `cache`, its animated instances posed at --time
    // (unless playsClip) and all of them looping with --loop; the settings carry the
    // switches given. --method sets every instance's method when given. Throws
    // CLI::ValidationError for options that do not fit a scene file (--pose, --anim,
    // --clip, more MODELs, course-file options).
    Scene load(AssetCache& cache) const;
    // The clip the first MODEL plays: --anim/--clip's (retargeted onto it), else MODEL's own
    // first (a BVH's motion), else null; a scene file's instances play none. Throws as
    // PoseOptions::chooseClip.
    ClipPtr clip(AssetCache& cache) const;
    // For titles and messages: "s.scene", "data/Model1", "data/Model1 and 2 more".
    std::string describe() const;

private:
    const CLI::Option* methodOption_ = nullptr;
};

}  // namespace marionette::cli
