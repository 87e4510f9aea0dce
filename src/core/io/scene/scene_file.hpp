// Scene files (.scene): several characters placed in one scene, with its camera, key light
// and floor. JSON (read with nlohmann-json), for example:
//
//     { "floor": true, "shadows": true, "reflection": false,
//       "camera": {"yaw": 20, "pitch": 10, "distance": 4, "target": [0, 0.8, 0]},
//       "light": {"direction": [-0.4, -1, -0.3]},
//       "instances": [
//         {"model": "data/course/Model1", "position": [-0.7, 0, 0]},
//         {"model": "data/course/Model2", "position": [0.7, 0, 0], "rotation": [0, 30, 0],
//          "pose": "wave.pose", "method": "dqs", "visible": true} ] }
//
// Scene-wide, every key optional: "camera" {"yaw", "pitch" (degrees, as render --camera),
// "distance" (> 0), "target" [x,y,z]}; "light" {"direction" [x,y,z], the way the light
// shines, not zero}; "floor", "shadows" (default true) and "reflection" (default false).
// "instances" (required; may be empty) lists objects with "model" (required: a file, a
// course prefix or a built-in name) and, optionally, "name", "position" [x,y,z], "rotation"
// [x,y,z] (degrees, R = Rz*Ry*Rx), "scale" (a number or [x,y,z], none zero), "pose" (a pose
// file) or "anim" (an animation file) with "clip" (its name; default the first),
// "time_offset" (seconds) and "loop", "method" (an id of the skinning method table),
// "color" [r,g,b] (0..1), "texture" (an image) and "visible". Paths are relative to the
// scene file.
//
// Errors name the file and the value's JSON pointer ("s.scene: /instances/1/scale: ...");
// syntax errors name the line. Unknown and repeated keys are errors.
//
// This is the file's content only: loading the models, poses and clips it names is
// scene_loader.hpp's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/placement.hpp"
#include "core/scene/scene_settings.hpp"

namespace marionette {

struct SceneFileInstance {
    std::string model;          // as written: relative to the scene file, or a built-in name
    std::string name;           // empty: the character's
    Placement placement;        // "position", "rotation" (degrees), "scale"
    std::string pose;           // a pose file, as written; empty: the rest pose
    std::string anim;           // an animation file, as written ...
    std::string clip;           // ... and its clip by name (empty: the first)
    float timeOffset = 0.0f;    // the clip's time 0 plays at scene time timeOffset
    bool loop = false;          // past its end, the clip loops (or holds its last key)
    std::string method;         // a skinning method id; empty: the default
    std::optional<Vec3> color;  // the base color over the material's
    std::string texture;        // an image over the material's texture, as written
    bool visible = true;

    friend bool operator==(const SceneFileInstance&, const SceneFileInstance&) = default;
};

struct SceneFile {
    SceneSettings settings;
    std::vector<SceneFileInstance> instances;

    friend bool operator==(const SceneFile&, const SceneFile&) = default;
};

// Throws InputError naming `source` (with the line for a syntax error, the JSON pointer of
// the value otherwise).
SceneFile parseSceneFile(std::string_view text, const std::string& source);
SceneFile readSceneFile(const std::string& path);

// Two-space indented JSON, each value on one line where it fits; every number in the
// shortest form that reads back as the same float. Values at their defaults are left out
// (the scene-wide switches and the light are always written).
std::string formatSceneFile(const SceneFile& scene);
void writeSceneFile(const std::string& path, const SceneFile& scene);

}  // namespace marionette
