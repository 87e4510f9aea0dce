#include "cli/scene_source.hpp"

#include <sstream>

#include "core/anim/scene_player.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/scene/scene_loader.hpp"
#include "core/scene/scene_layout.hpp"

namespace marionette::cli {

bool isSceneFile(const std::string& model) { return lowerExtension(model) == ".scene"; }

void SceneSource::add(CLI::App& cmd, bool required) {
    model.add(cmd, required);
    cmd.add_option("MORE", moreModels, "More characters, side by side with MODEL, spaced by their bounding boxes");
    pose.add(cmd);
    methodOption_ = addMethodOption(cmd, method);
    auto* on = cmd.add_flag("--shadows", shadows, "Shadows of the characters on the floor (the default)");
    auto* off = cmd.add_flag("--no-shadows", noShadows, "No shadows on the floor");
    on->excludes(off);
    auto* mirror = cmd.add_flag("--reflection", reflection, "The floor mirrors the characters, fading with height (default: off)");
    auto* noMirror = cmd.add_flag("--no-reflection", noReflection, "No reflection, whatever a scene file says");
    mirror->excludes(noMirror);
    cmd.add_option("--light", light, "X,Y,Z: the direction the key light shines in, world space (default: a scene's "
                                     "own, else -0.4,-1,-0.3: from above, the right and the front)");
}

namespace {
Vec3 parseDirection(const std::string& text) {
    std::istringstream in(text);
    Vec3 d;
    char comma1 = 0, comma2 = 0, extra = 0;
    if (!(in >> d.x() >> comma1 >> d.y() >> comma2 >> d.z()) || comma1 != ',' || comma2 != ',' || (in >> extra) ||
        !d.allFinite())
        throw CLI::ValidationError("--light", "'" + text + "' is not X,Y,Z");
    if (!(d.norm() > 1e-12f)) throw CLI::ValidationError("--light", "the light's direction is zero");
    return d;
}
}  // namespace

Scene SceneSource::load(AssetCache& cache) const {
    Scene scene;
    if (isSceneFile(model.model)) {
        // --time (and --loop) pick the moment of the scene's own clips; a pose or clip of
        // the command line's would have no instance to go to.
        if (!pose.pose.empty()) throw CLI::ValidationError("--pose", "a scene file gives its instances' poses itself");
        if (!pose.anim.empty() || !pose.clip.empty())
            throw CLI::ValidationError(!pose.anim.empty() ? "--anim" : "--clip",
                                       "a scene file gives its instances' clips itself (each instance's \"anim\")");
        if (!moreModels.empty())
            throw CLI::ValidationError("MORE", "a scene file names its models itself; give it alone");
        if (!model.skel.empty() || !model.mesh.empty() || !model.weights.empty() || model.skin >= 0 || model.rawWeights)
            throw CLI::ValidationError("MODEL", "--skel, --mesh, --weights, --skin and --raw-weights are for one model, "
                                                "not for a scene file");
        scene = loadScene(model.model, cache);
        if (pose.loop)
            for (Instance& i : scene.instances) i.animation.loop = i.animation.loop || i.animation.clip != nullptr;
        // A picture shows the scene at --time (0 by default): the first frame of its video.
        if (!playsClip) ScenePlayer().apply(scene, pose.time);
    } else {
        const AssetSpec first = model.spec();
        const Asset& asset = cache.asset(first);
        const CharacterPtr character = pickCharacter(asset, first);
        printWarnings(*character);
        Instance& instance = scene.instances.emplace_back(character);
        instance.source.model = first.model;
        if (!playsClip) instance.setPose(pose.resolve(asset, character));
        if (pose.given()) {
            instance.source.pose = pose.pose;
            instance.source.poseRevision = instance.poseRevision();
        }
        for (const std::string& more : moreModels) {
            AssetSpec spec = AssetSpec::fromArgument(more);
            spec.rawWeights = model.rawWeights;
            const CharacterPtr c = cache.character(spec);
            printWarnings(*c);
            scene.instances.emplace_back(c).source.model = more;
        }
        if (!moreModels.empty()) arrangeSideBySide(scene);
    }
    const bool methodGiven = methodOption_ && methodOption_->count() > 0;
    if (methodGiven || !isSceneFile(model.model))
        for (Instance& i : scene.instances) i.method = &methodFromId(method);
    SceneSettings& s = scene.settings;
    if (shadows) s.shadows = true;
    if (noShadows) s.shadows = false;
    if (reflection) s.reflection = true;
    if (noReflection) s.reflection = false;
    if (!light.empty()) s.lightDirection = parseDirection(light);
    return scene;
}

ClipPtr SceneSource::clip(AssetCache& cache) const {
    if (isSceneFile(model.model)) return nullptr;
    const AssetSpec first = model.spec();
    const Asset& asset = cache.asset(first);
    if (pose.animated()) return pose.chooseClip(asset, pickCharacter(asset, first)).clip;
    return asset.clips.empty() ? nullptr : asset.clips.front();
}

std::string SceneSource::describe() const {
    const std::string first = isSceneFile(model.model) ? model.model : model.spec().describe();
    if (moreModels.empty()) return first;
    return first + " and " + std::to_string(moreModels.size()) + " more";
}

}  // namespace marionette::cli
