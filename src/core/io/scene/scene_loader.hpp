// Scenes to and from files: what a scene file names, loaded (models through an AssetCache,
// so instances of one model share one Character; pose files; clips), and a Scene saved
// back as a file with everything it needs.
#pragma once

#include <string>
#include <vector>

#include "core/io/asset_cache.hpp"
#include "core/io/scene/scene_file.hpp"
#include "core/scene/scene.hpp"

namespace marionette {

// Reads the scene file at `path` and everything it names, relative to its folder. Errors
// name the scene file and the instance's JSON pointer ("s.scene: /instances/1: no model
// 'Model9': ..."), with the inner file's line where the error is in a model or pose file.
Scene loadScene(const std::string& path, AssetCache& cache);
// The same for a file already read; `path` is where it was read from.
Scene buildScene(const SceneFile& file, const std::string& path, AssetCache& cache);

// A pose that saving a scene writes to a file of its own.
struct PoseToSave {
    int instance;
    std::string path;  // as the program opens it
};

// `scene` as a file saved at `path`: paths relative to its folder, built-in names as they
// are. An instance whose pose is not its rest pose, and not (still) what a pose file
// gave, gets a pose file beside the scene file, "<scene stem>.<instance name>.pose",
// listed in `poses`. Instances with a clip store the clip, not a pose.
SceneFile describeScene(const Scene& scene, const std::string& path, std::vector<PoseToSave>& poses);

// Writes the pose files describeScene asks for, then the scene file, each atomically.
// Returns every instance's source as saved (its pose file now, at its current revision),
// for a caller that keeps the scene to adopt.
std::vector<InstanceSource> saveScene(const std::string& path, const Scene& scene);

// A path as a file in folder `base` names it ("../data/Model1"), made lexically (links
// are kept as the user wrote them); absolute when the two share no root.
std::string relativePath(const std::string& path, const std::string& base);

}  // namespace marionette
