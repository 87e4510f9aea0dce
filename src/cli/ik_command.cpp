// `marionette ik MODEL [--pose START] --effector J --target X,Y,Z [--effector J2 --target ...]
//  [--pin J]... [--solver two-bone|ccd|fabrik|dls] [--chain N] [--limits FILE]
//  [--iterations K] [--tolerance D] [--json] -o OUT.pose`
//
// Solves inverse kinematics and writes the pose (pose file v2). Targets are in the
// character's space, as `marionette joints` prints positions. Per effector it prints the
// distance left, the iterations and the time (or one JSON line). Exit 0 when every effector
// is within the tolerance (default 1e-4 of the skeleton's size), 3 when one is not: the pose
// is written all the same, the chain stretched as far towards the target as it goes.
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/model_options.hpp"
#include "core/builtin/builtin_limits.hpp"
#include "core/ik/ik_solver.hpp"
#include "core/ik/joint_limits.hpp"
#include "core/io/limits/limits_file.hpp"
#include "core/io/pose_file.hpp"
#include "core/pose/forward_kinematics.hpp"

namespace marionette::cli {

namespace {

struct IkArgs {
    ModelOptions model;
    PoseOptions pose;
    std::vector<std::string> effectors, targets, pins, poles;
    std::string solver;
    int chain = 0;
    std::string limits;
    bool noLimits = false;
    int iterations = 0;
    double tolerance = 0;
    float softness = 0;
    bool moveRoot = false;
    bool json = false;
    std::string output;
};

// "X,Y,Z" as three finite numbers.
Vec3 parsePoint(const std::string& text, const std::string& option) {
    Vec3 v;
    std::size_t at = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t comma = text.find(',', at);
        const std::string field = text.substr(at, k < 2 ? comma - at : std::string::npos);
        if ((k < 2 && comma == std::string::npos) || field.empty())
            throw CLI::ValidationError(option, "expected X,Y,Z (three numbers), got '" + text + "'");
        std::size_t used = 0;
        float value = 0;
        try {
            value = std::stof(field, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != field.size() || !std::isfinite(value))
            throw CLI::ValidationError(option, "'" + field + "' in '" + text + "' is not a finite number");
        v[k] = value;
        at = comma + 1;
    }
    return v;
}

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", v);
    return buffer;
}

std::string point(const Vec3& p) { return "[" + number(p.x()) + "," + number(p.y()) + "," + number(p.z()) + "]"; }

void run(const IkArgs& args) {
    const Asset asset = args.model.loadAsset();
    const CharacterPtr c = pickCharacter(asset, args.model.spec());
    printWarnings(*c);
    const Skeleton& s = c->skeleton;
    if (args.effectors.size() != args.targets.size())
        throw CLI::ValidationError("--target", "give one --target per --effector (" + std::to_string(args.effectors.size()) +
                                                   " effectors, " + std::to_string(args.targets.size()) + " targets)");
    if (!args.poles.empty() && args.poles.size() != args.effectors.size())
        throw CLI::ValidationError("--pole", "give one --pole per --effector, or none");

    IkProblem problem;
    for (std::size_t k = 0; k < args.effectors.size(); ++k) {
        IkGoal g;
        g.effector = jointFromArgument(s, args.effectors[k], "--effector");
        g.target = parsePoint(args.targets[k], "--target");
        if (!args.poles.empty()) g.pole = parsePoint(args.poles[k], "--pole");
        for (const IkGoal& other : problem.goals)
            if (other.effector == g.effector)
                throw CLI::ValidationError("--effector", "joint '" + args.effectors[k] + "' is given twice");
        problem.goals.push_back(g);
    }
    for (const std::string& p : args.pins) {
        const int j = jointFromArgument(s, p, "--pin");
        for (const IkGoal& g : problem.goals)
            if (g.effector == j)
                throw CLI::ValidationError("--pin", "joint '" + p + "' is an effector; a pinned joint cannot move to a target");
        problem.pins.push_back(j);
    }

    // The solver: as asked, else two-bone for a chain of 2 and damped least squares otherwise.
    const IkSolverInfo& solver = args.solver.empty() ? defaultIkSolver(args.chain) : *findIkSolver(args.solver);
    if (solver.fixedChain > 0 && args.chain > 0 && args.chain != solver.fixedChain)
        throw CLI::ValidationError("--chain", std::string(solver.id) + " solves a chain of " +
                                                  std::to_string(solver.fixedChain) + " joints, not " +
                                                  std::to_string(args.chain));
    IkSettings& settings = problem.settings;
    settings.chainLength = solver.fixedChain > 0 ? solver.fixedChain : args.chain;
    settings.iterations = args.iterations;
    const double tolerance = args.tolerance > 0 ? args.tolerance : 1e-4 * skeletonSize(s);
    // The solvers aim ten times closer, so that the pose as written (its angles rounded to
    // floats and read back) still lies well within the tolerance.
    settings.tolerance = static_cast<float>(0.1 * tolerance);
    settings.softness = args.softness;
    settings.translateRoot = args.moveRoot;

    std::optional<JointLimits> limits;
    if (!args.limits.empty()) limits = readLimits(args.limits, s);
    else if (!args.noLimits) limits = builtinLimits(*c);
    if (limits) problem.limits = &*limits;

    Pose pose = args.pose.resolve(asset, c);
    AffineList world;
    forwardKinematics(s, pose, world);
    const AffineList start = world;
    const std::unique_ptr<IkSolver> ik = solver.make();
    const IkReport& report = ik->solve(s, problem, pose, world);
    writePose(args.output, pose, s);

    // Measured again from the pose as written and read back, as a user checking with
    // `marionette joints --pose OUT` would.
    AffineList written;
    forwardKinematics(s, readPose(args.output, s), written);
    int missed = 0;
    std::string json = "{\"solver\":\"" + std::string(solver.id) + "\",\"chain\":" + std::to_string(settings.chainLength) +
                       ",\"tolerance\":" + number(tolerance) + ",\"iterations\":" + std::to_string(report.iterations) +
                       ",\"time_us\":" + number(report.seconds * 1e6) + ",\"effectors\":[";
    for (std::size_t k = 0; k < problem.goals.size(); ++k) {
        const IkGoal& g = problem.goals[k];
        const IkGoalReport& r = report.goals[k];
        const Vec3 at = written[g.effector].translation();
        const double distance = (at - g.target).norm();
        const bool reached = distance <= tolerance;
        missed += !reached;
        const std::string& name = s.joint(g.effector).name;
        if (!args.json) {
            std::printf("%d %s: distance %s, %d iterations, %.1f us, %s\n", g.effector, name.c_str(),
                        number(distance).c_str(), r.iterations, r.seconds * 1e6, reached ? "reached" : "not reached");
        }
        json += std::string(k ? "," : "") + "{\"index\":" + std::to_string(g.effector) + ",\"name\":" +
                nlohmann::json(name).dump() + ",\"target\":" + point(g.target) + ",\"position\":" + point(at) +
                ",\"distance\":" + number(distance) + ",\"iterations\":" + std::to_string(r.iterations) +
                ",\"time_us\":" + number(r.seconds * 1e6) + ",\"reached\":" + (reached ? "true" : "false") + "}";
    }
    json += "],\"pins\":[";
    for (std::size_t k = 0; k < problem.pins.size(); ++k) {
        const int p = problem.pins[k];
        const double moved = (written[p].translation() - start[p].translation()).norm();
        json += std::string(k ? "," : "") + "{\"index\":" + std::to_string(p) + ",\"name\":" +
                nlohmann::json(s.joint(p).name).dump() + ",\"moved\":" + number(moved) + "}";
        if (!args.json) std::printf("pin %d %s: moved %s\n", p, s.joint(p).name.c_str(), number(moved).c_str());
    }
    json += "],\"reached\":" + std::string(missed ? "false" : "true") + ",\"output\":" + nlohmann::json(args.output).dump() + "}";
    if (args.json) std::printf("%s\n", json.c_str());
    if (missed > 0) {
        std::fprintf(stderr,
                     "marionette: ik: %d of %zu effectors not within %s of their targets (out of reach, or held by "
                     "limits or pins); wrote the closest pose to %s\n",
                     missed, problem.goals.size(), number(tolerance).c_str(), args.output.c_str());
        throw CLI::RuntimeError(kExitUnreachable);
    }
}

}  // namespace

void addIkCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("ik", "Inverse kinematics: turn chains so effectors reach targets; write the pose");
    auto args = std::make_shared<IkArgs>();
    args->model.add(*cmd);
    args->pose.add(*cmd);
    std::vector<std::string> ids;
    std::string solvers;
    for (const IkSolverInfo& s : ikSolvers()) {
        ids.push_back(s.id);
        solvers += std::string(" ") + s.id + " (" + s.summary + ");";
    }
    solvers.pop_back();
    cmd->add_option("--effector,-e", args->effectors, "A joint to move (name or index); one --target each, in order")
        ->required()
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--target,-t", args->targets, "Where it goes: X,Y,Z in the character's space, as `joints` prints")
        ->required()
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--pin", args->pins, "A joint that stays where it is (repeatable)")->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--solver,-s", args->solver,
                    "Solver:" + solvers + ". Default: two-bone for --chain 2, dls otherwise")
        ->check(CLI::IsMember(ids));
    cmd->add_option("--chain,-n", args->chain,
                    "Joints above each effector that turn (default: up to the root or the first pinned joint)")
        ->check(CLI::PositiveNumber);
    auto* limitsOption = cmd->add_option("--limits", args->limits,
                    "Joint limits (.limits: 'JOINT xmin xmax ymin ymax zmin zmax' degrees, or 'JOINT cone S twist A B'); "
                    "the built-in characters have their own");
    cmd->add_flag("--no-limits", args->noLimits, "Ignore a built-in character's joint limits")->excludes(limitsOption);
    cmd->add_option("--iterations,-k", args->iterations, "Iterations at most (default: the solver's)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--tolerance", args->tolerance, "Distance that counts as reached (default: 1e-4 of the skeleton's size)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--pole", args->poles, "two-bone: a point X,Y,Z the middle joint bends towards; one per --effector")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_option("--softness", args->softness, "two-bone: the fraction of the reach approached softly (default 0: exact)")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_flag("--move-root", args->moveRoot, "dls: the root may move too (e.g. the hips, with the feet pinned)");
    cmd->add_flag("--json", args->json, "One JSON line: solver, per effector distance/iterations/time, pins, reached");
    cmd->add_option("-o,--output", args->output, "Output pose file (pose v2)")->required();
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
