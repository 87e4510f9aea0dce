// PoseOptions (model_options.hpp): --pose, or --anim/--clip/--time/--loop.
#include <cmath>
#include <cstdio>

#include "cli/model_options.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/retarget.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/number_format.hpp"
#include "core/io/pose_file.hpp"

namespace marionette::cli {

namespace {

std::string clipNames(const std::vector<ClipPtr>& clips) {
    std::string names;
    for (std::size_t i = 0; i < clips.size(); ++i)
        names += (i ? ", " : "") + std::to_string(i) + " '" + clips[i]->name + "'";
    return names;
}

ClipPtr pick(const std::vector<ClipPtr>& clips, const std::string& wanted, const std::string& from) {
    if (clips.empty()) throw std::invalid_argument(from + " has no clips");
    if (wanted.empty()) return clips.front();
    const int i = findClip(clips, wanted);
    if (i < 0) throw std::invalid_argument(from + " has no clip '" + wanted + "' (its clips: " + clipNames(clips) + ")");
    return clips[i];
}

}  // namespace

int findClip(const std::vector<ClipPtr>& clips, const std::string& nameOrIndex) {
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (clips[i]->name == nameOrIndex) return static_cast<int>(i);
    std::size_t used = 0;
    int index = -1;
    try {
        index = std::stoi(nameOrIndex, &used);
    } catch (const std::exception&) {
        return -1;
    }
    return used == nameOrIndex.size() && index >= 0 && index < static_cast<int>(clips.size()) ? index : -1;
}

void PoseOptions::add(CLI::App& cmd) {
    auto* p = cmd.add_option("--pose,-p", pose,
                             "Pose file: one 'rx ry rz [t X Y Z] [s X Y Z]' line per joint, radians (default: the rest pose)");
    auto* a = cmd.add_option("--anim", anim,
                             "Motion: a .keys, BVH, glTF or other file with clips, played at --time (a clip made for "
                             "another skeleton is retargeted onto MODEL by joint names)");
    auto* c = cmd.add_option("--clip", clip, "Which clip of --anim's file (or of MODEL's own), by name or index (default: the first)");
    timeOption_ = cmd.add_option("--time", time, "Clip time in seconds (BVH frame k is at k * Frame Time)")
                      ->check(CLI::Validator([](std::string& v) {
                          try {
                              return std::isfinite(std::stod(v)) ? std::string() : "--time must be a finite number of seconds";
                          } catch (const std::exception&) {
                              return std::string("--time must be a number of seconds");
                          }
                      }, "SECONDS"));
    auto* l = cmd.add_flag("--loop", loop, "Past the clip's end, start over (default: hold the last key, and the first before 0)");
    for (CLI::Option* o : {a, c, timeOption_, l}) p->excludes(o);
}

ClipChoice PoseOptions::chooseClip(const Asset& model, const CharacterPtr& character) const {
    ClipChoice choice;
    if (anim.empty()) {
        if (model.clips.empty()) throw std::invalid_argument(model.source + " has no clips of its own: give --anim FILE");
        choice.from = model.source;
        choice.clip = pick(model.clips, clip, model.source + " (MODEL)");
        return choice;
    }
    choice.from = anim;
    AssetSpec spec = AssetSpec::fromArgument(anim);
    spec.clipsFor = character;  // .keys lines are relative to this character's rest pose
    const Asset file = marionette::loadAsset(spec);
    const ClipPtr picked = pick(file.clips, clip, anim);
    if (file.characters.empty()) {
        choice.clip = picked;  // made for this character (a .keys file), or for its joint indices
        return choice;
    }
    RetargetReport report;
    choice.clip = clipOnto(picked, file.characters.front()->skeleton, character->skeleton, &report);
    choice.retargeted = choice.clip != picked;
    if (choice.retargeted)
        std::fprintf(stderr, "marionette: note: %s's clip '%s' retargeted onto %s by joint names: %d of %d joints driven (hip height ratio %s)\n",
                     anim.c_str(), picked->name.c_str(), character->name.c_str(), report.drivenJoints, character->skeleton.size(),
                     shortest(report.heightRatio).c_str());
    return choice;
}

Pose PoseOptions::resolve(const Asset& model, const CharacterPtr& character) const {
    if (!pose.empty()) return readPose(pose, character->skeleton);
    if (!animated()) return Pose::rest(character->skeleton);
    if (!timeGiven()) throw CLI::ValidationError("--time", "--anim and --clip need --time SECONDS: the clip time to pose at");
    const ClipChoice choice = chooseClip(model, character);
    return evaluateClip(*choice.clip, character->skeleton, clipTime(time, choice.clip->duration, loop));
}

std::string PoseOptions::describe() const {
    if (!pose.empty()) return " with " + pose;
    if (!animated()) return "";
    std::string s = " with " + (anim.empty() ? std::string("its clip") : anim);
    if (!clip.empty()) s += " clip " + clip;
    return s + " at " + shortest(time) + " s" + (loop ? " (looped)" : "");
}

}  // namespace marionette::cli
