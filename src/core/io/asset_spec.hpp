// MODEL, resolved in exactly one place: what the user typed (a course prefix, a file of
// any registered format, or a built-in character's name) plus the options every command
// shares. loadAsset() picks the format and reads it.
#pragma once

#include <string>

#include "core/io/asset.hpp"

namespace marionette {

struct AssetSpec {
    std::string model;                // as typed; empty with only explicit course files
    std::string skel, mesh, weights;  // explicit course files: override the prefix's
    bool rawWeights = false;          // keep weight rows as in the file (no normalization)
    bool weightsOptional = false;     // a course prefix without .attach still loads (rigid to the root)
    int skin = -1;                    // which character, where a file has several (-1: the first)
    // The character a clips-only file (.keys) is read for: its joint lines are relative to
    // this character's rest pose (io/keys/keys_file.hpp). Null: an identity rest pose.
    CharacterPtr clipsFor;

    static AssetSpec fromArgument(std::string model) {
        AssetSpec s;
        s.model = std::move(model);
        return s;
    }
    bool hasExplicitCourseFiles() const { return !skel.empty() || !mesh.empty() || !weights.empty(); }
    // For titles and messages: "built-in humanoid", "data/Model1", "model.glb".
    std::string describe() const;
};

// Reads whatever `spec` names. Throws InputError (file:line: what, or file: /json/pointer:
// what) for bad files and std::invalid_argument for a MODEL that names nothing.
Asset loadAsset(const AssetSpec& spec);

// The asset's character that spec.skin picks (the first when -1). Throws
// std::invalid_argument when it has none or fewer.
CharacterPtr pickCharacter(const Asset& asset, const AssetSpec& spec);
CharacterPtr loadCharacter(const AssetSpec& spec);

}  // namespace marionette
