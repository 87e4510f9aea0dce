// The options every subcommand that reads a character shares, resolved in one place:
// MODEL (a course prefix, a file of any registered format, or a built-in name), the
// explicit course files, --skin, --raw-weights; and the pose to put it in.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/io/asset_spec.hpp"
#include "core/pose/pose.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette::cli {

struct ModelOptions {
    std::string model;
    std::string skel, mesh, weights;
    bool rawWeights = false;
    int skin = -1;

    // required: MODEL (or --skel) must be given; otherwise the default character is used.
    void add(CLI::App& cmd, bool required = true);
    AssetSpec spec() const;
    Asset loadAsset() const { return marionette::loadAsset(spec()); }
    CharacterPtr load() const { return loadCharacter(spec()); }
};

// The clip a command plays: which one, from which file, made for the command's character.
struct ClipChoice {
    ClipPtr clip;
    std::string from;       // the file it came from, for messages
    bool retargeted = false;
};

// The pose a command puts its character in: --pose FILE, or a clip at a time,
// --anim FILE [--clip C] --time T [--loop], where FILE is a .keys, BVH or any file with clips
// (glTF, Assimp's) and a clip made for another skeleton is retargeted onto the character by
// joint names; when MODEL itself carries clips, --clip C --time T alone will do. Without
// any: the rest pose. A time past either end holds the end's keys, unless --loop.
struct PoseOptions {
    std::string pose, anim, clip;
    float time = 0;
    bool loop = false;

    void add(CLI::App& cmd);
    bool given() const { return !pose.empty() || animated(); }
    bool animated() const { return !anim.empty() || !clip.empty() || timeGiven(); }
    bool timeGiven() const { return timeOption_ && timeOption_->count() > 0; }

    // The clip --anim and --clip pick (MODEL's own without --anim), for `character`. Throws
    // std::invalid_argument when there is none or no such clip.
    ClipChoice chooseClip(const Asset& model, const CharacterPtr& character) const;
    // The pose: --pose's, the clip's at --time, or the rest pose. `model` is what MODEL held.
    Pose resolve(const Asset& model, const CharacterPtr& character) const;
    // For messages: " with wave.pose", " with walk.bvh at 0.5 s", or "".
    std::string describe() const;

private:
    CLI::Option* timeOption_ = nullptr;
};

// A clip by name, else by index ("walk", "2"); -1 when there is none.
int findClip(const std::vector<ClipPtr>& clips, const std::string& nameOrIndex);

// --method M, its choices read from the skinning method table.
CLI::Option* addMethodOption(CLI::App& cmd, std::string& id, const std::string& what = "Skinning method");
const SkinningMethod& methodFromId(const std::string& id);

// A joint by name or index (render --joint, ik --effector ...); throws CLI::ValidationError
// naming `option` when the skeleton has no such joint.
int jointFromArgument(const Skeleton& skeleton, const std::string& text, const std::string& option);

// Prints the character's warnings on stderr, one `warning:` line each.
void printWarnings(const Character& character);

}  // namespace marionette::cli
