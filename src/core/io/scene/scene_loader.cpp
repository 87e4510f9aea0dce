#include "core/io/scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "core/error.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/pose_file.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

namespace fs = std::filesystem;

namespace {

bool isBuiltinName(const std::string& model) {
    const AssetFormat* f = findAssetFormat(AssetSpec::fromArgument(model));
    return f && std::string_view(f->id) == "builtin";
}

// A path the scene file gives, as the program opens it: relative to the scene's folder.
std::string resolve(const std::string& written, const fs::path& folder) {
    const fs::path p(written);
    return p.is_absolute() ? written : (folder / p).lexically_normal().string();
}

// A model: a path beside the scene (a file, or a course prefix P for P.skel) or, where
// none is there, a built-in character's name.
std::string resolveModel(const std::string& written, const fs::path& folder) {
    const std::string path = resolve(written, folder);
    if (fs::exists(path) || fs::exists(path + ".skel")) return path;
    return isBuiltinName(written) ? written : path;
}

std::string instanceLabel(const std::string& pointer, const SceneFileInstance& i) {
    return pointer + " (model \"" + i.model + "\")";
}

// Runs f; any error it throws comes out as the scene's, naming the instance.
template <class F>
auto forInstance(const std::string& scenePath, const std::string& label, F&& f) {
    try {
        return f();
    } catch (const InputError& e) {
        throw InputError(scenePath, 0, label + ": " + e.what());
    } catch (const std::invalid_argument& e) {
        throw InputError(scenePath, 0, label + ": " + e.what());
    }
}

ClipPtr findClip(const Asset& asset, const std::string& name) {
    if (asset.clips.empty()) throw std::invalid_argument(asset.source + ": holds no animation clip");
    if (name.empty()) return asset.clips.front();
    std::string names;
    for (const ClipPtr& c : asset.clips) {
        if (c->name == name) return c;
        names += (names.empty() ? "\"" : ", \"") + c->name + "\"";
    }
    throw std::invalid_argument(asset.source + ": no clip \"" + name + "\" (it has " + names + ")");
}

void checkClipFits(const Clip& clip, const Skeleton& skeleton, const std::string& source) {
    for (const JointTrack& t : clip.tracks)
        if (t.joint < 0 || t.joint >= skeleton.size())
            throw std::invalid_argument(source + ": clip \"" + clip.name + "\" moves joint " + std::to_string(t.joint) +
                                        ", and the skeleton has " + std::to_string(skeleton.size()) + " joints");
}

// A name that is safe in a file name: letters, digits, '.', '-' and '_'.
std::string fileNamePart(const std::string& name) {
    std::string out;
    for (unsigned char c : name) out += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? char(c) : '_';
    return out.empty() || out.front() == '.' ? "instance" + out : out;
}

}  // namespace

std::string relativePath(const std::string& path, const std::string& base) {
    const fs::path target = fs::absolute(path).lexically_normal();
    const fs::path from = fs::absolute(base.empty() ? "." : base).lexically_normal();
    const fs::path relative = target.lexically_relative(from);
    return relative.empty() ? target.string() : relative.string();
}

Scene buildScene(const SceneFile& file, const std::string& path, AssetCache& cache) {
    const fs::path folder = fs::path(path).parent_path();
    Scene scene;
    scene.settings = file.settings;
    scene.instances.reserve(file.instances.size());
    for (std::size_t k = 0; k < file.instances.size(); ++k) {
        const SceneFileInstance& in = file.instances[k];
        const std::string pointer = "/instances/" + std::to_string(k);
        const std::string label = instanceLabel(pointer, in);
        const std::string model = resolveModel(in.model, folder);
        const CharacterPtr character =
            forInstance(path, label, [&] { return cache.character(AssetSpec::fromArgument(model)); });
        Instance& instance = scene.instances.emplace_back(character, in.name);
        instance.source.model = model;
        instance.placement = in.placement;
        instance.method = in.method.empty() ? &defaultSkinningMethod() : findSkinningMethod(in.method);
        instance.visible = in.visible;
        instance.color = in.color;
        if (!in.texture.empty()) {
            instance.texture = resolve(in.texture, folder);
            if (!fs::is_regular_file(instance.texture))
                throw InputError(path, 0, pointer + "/texture: no image file " + instance.texture);
        }
        if (!in.pose.empty()) {
            instance.source.pose = resolve(in.pose, folder);
            instance.setPose(forInstance(path, pointer + "/pose",
                                         [&] { return readPose(instance.source.pose, character->skeleton); }));
            instance.source.poseRevision = instance.poseRevision();
        }
        if (!in.anim.empty()) {
            instance.source.anim = resolve(in.anim, folder);
            instance.animation.clip = forInstance(path, pointer + "/anim", [&] {
                // A .keys file's lines are relative to the character's rest pose: read it for
                // this character, as `--anim` does (AssetSpec::clipsFor).
                AssetSpec spec = AssetSpec::fromArgument(instance.source.anim);
                spec.clipsFor = character;
                const Asset& asset = cache.asset(spec);
                ClipPtr clip = findClip(asset, in.clip);
                checkClipFits(*clip, character->skeleton, asset.source);
                return clip;
            });
            instance.animation.timeOffset = in.timeOffset;
            instance.animation.loop = in.loop;
        }
    }
    return scene;
}

Scene loadScene(const std::string& path, AssetCache& cache) { return buildScene(readSceneFile(path), path, cache); }

SceneFile describeScene(const Scene& scene, const std::string& path, std::vector<PoseToSave>& poses) {
    const fs::path folder = fs::path(path).parent_path();
    const std::string stem = fs::path(path).stem().string();
    auto relative = [&](const std::string& p) { return relativePath(p, folder.string()); };
    SceneFile out;
    out.settings = scene.settings;
    std::set<std::string> poseFiles;
    for (int k = 0; k < scene.size(); ++k) {
        const Instance& i = scene.instances[k];
        SceneFileInstance& f = out.instances.emplace_back();
        const std::string& model = i.source.model.empty() ? i.character().name : i.source.model;
        f.model = isBuiltinName(model) ? model : relative(model);
        if (i.name != i.character().name) f.name = i.name;
        f.placement = i.placement;
        if (i.method != &defaultSkinningMethod()) f.method = i.method->id;
        f.color = i.color;
        if (!i.texture.empty()) f.texture = relative(i.texture);
        f.visible = i.visible;
        if (i.animation.clip) {
            f.anim = relative(i.source.anim);
            f.clip = i.animation.clip->name;
            f.timeOffset = i.animation.timeOffset;
            f.loop = i.animation.loop;
        } else if (!i.source.pose.empty() && i.source.poseRevision == i.poseRevision()) {
            f.pose = relative(i.source.pose);
        } else if (!isRestPose(i.character().skeleton, i.pose())) {
            // A pose of its own, beside the scene: "walk.Model1.pose", "walk.Model1-2.pose", ...
            const std::string base = stem + "." + fileNamePart(i.name);
            std::string name = base + ".pose";
            for (int n = 2; !poseFiles.insert(name).second; ++n) name = base + "-" + std::to_string(n) + ".pose";
            const std::string posePath = (folder / name).string();
            poses.push_back({k, posePath});
            f.pose = name;
        }
    }
    return out;
}

std::vector<InstanceSource> saveScene(const std::string& path, const Scene& scene) {
    std::vector<PoseToSave> poses;
    const SceneFile file = describeScene(scene, path, poses);
    std::vector<InstanceSource> sources;
    for (const Instance& i : scene.instances) sources.push_back(i.source);
    for (const PoseToSave& p : poses) {
        const Instance& i = scene.instances[p.instance];
        writePose(p.path, i.pose(), i.character().skeleton);
        sources[p.instance].pose = p.path;
        sources[p.instance].poseRevision = i.poseRevision();
    }
    writeSceneFile(path, file);
    return sources;
}

}  // namespace marionette
