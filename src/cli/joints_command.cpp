// `marionette joints MODEL [--pose P | --anim FILE --time T] [--json]`: every joint's world position after forward
// kinematics, one line a joint in joint order, `index name x y z` (9 significant digits),
// or one JSON object. The plain way to check FK, animation and IK from outside.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/scene/instance.hpp"

namespace marionette::cli {

namespace {

struct JointsArgs {
    ModelOptions model;
    PoseOptions pose;
    bool json = false;
};

void run(const JointsArgs& args) {
    const Asset asset = args.model.loadAsset();
    const CharacterPtr c = pickCharacter(asset, args.model.spec());
    Instance instance(c);
    instance.setPose(args.pose.resolve(asset, c));
    const AffineList& world = instance.jointWorld();
    const Skeleton& s = c->skeleton;
    if (!args.json) {
        for (int j = 0; j < s.size(); ++j) {
            const Vec3 p = world[j].translation();
            std::printf("%d %s %.9g %.9g %.9g\n", j, s.joint(j).name.c_str(), p.x(), p.y(), p.z());
        }
        return;
    }
    // Built by hand so the numbers keep the text form's 9 significant digits; the names go
    // through nlohmann::json for their escaping.
    std::string out = "{\"joints\":[";
    char number[64];
    for (int j = 0; j < s.size(); ++j) {
        const Vec3 p = world[j].translation();
        std::snprintf(number, sizeof number, "[%.9g,%.9g,%.9g]", p.x(), p.y(), p.z());
        out += std::string(j ? "," : "") + "{\"index\":" + std::to_string(j) +
               ",\"name\":" + nlohmann::json(s.joint(j).name).dump() + ",\"position\":" + number + "}";
    }
    out += "]}";
    std::printf("%s\n", out.c_str());
}

}  // namespace

void addJointsCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("joints", "Print every joint's world position after forward kinematics");
    auto args = std::make_shared<JointsArgs>();
    args->model.add(*cmd);
    args->pose.add(*cmd);
    cmd->add_flag("--json", args->json, "One JSON object: {\"joints\":[{\"index\",\"name\",\"position\":[x,y,z]}]}");
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
