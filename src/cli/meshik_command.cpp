// `marionette meshik`: mesh-based inverse kinematics (docs/mesh-ik.md). Poses a mesh by
// moving a few of its vertices, with the space of plausible shapes learned from examples:
//
//   marionette meshik --rest REST.obj --examples E1.obj E2.obj ... --handles H.txt
//                     [--freeze F.txt] [--iterations K] [--json] -o OUT.obj
//   marionette meshik MODEL --example-poses P1.pose P2.pose ... [--method M] --handles H.txt ...
//   marionette meshik MODEL --anim FILE [--clip C] --example-times T1 T2 ... [--loop] [--method M] ...
//
// The second form takes the examples from poses of a character, skinned by --method; the
// third from frames of a clip (--anim and --clip as in pose/render/joints; MODEL's own clip
// without --anim), each frame's pose skinned the same way. The rest is the character's rest
// mesh, and the skeleton is not used after that.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/error.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/obj/obj_writer.hpp"
#include "core/io/pose_file.hpp"
#include "core/meshik/example_sources.hpp"
#include "core/meshik/handles_file.hpp"
#include "core/meshik/meshik_solver.hpp"

namespace marionette::cli {

namespace {

struct MeshIkArgs {
    ModelOptions model;
    std::string rest, handles, freeze, output, method;
    std::vector<std::string> examples, examplePoses;
    // Frames of a clip: PoseOptions' --anim and --clip (chooseClip), at --example-times.
    PoseOptions clip;
    std::vector<float> exampleTimes;
    bool fromClip() const { return !clip.anim.empty() || !clip.clip.empty() || !exampleTimes.empty() || clip.loop; }
    int iterations = 20;
    bool json = false;
};

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The rest mesh and the examples, from OBJ files or from poses of a character.
struct Examples {
    Mesh rest;
    std::string restName;
    std::vector<meshik::ExampleMesh> examples;
};

Examples loadExamples(const MeshIkArgs& a) {
    Examples out;
    if (!a.rest.empty()) {
        out.rest = readObj(a.rest);
        out.restName = a.rest;
        out.examples = meshik::examplesFromObjFiles(out.rest, a.rest, a.examples);
        return out;
    }
    const Asset asset = a.model.loadAsset();
    const CharacterPtr c = pickCharacter(asset, a.model.spec());
    printWarnings(*c);
    if (!c->hasMesh()) throw std::invalid_argument(a.model.spec().describe() + ": no mesh to pose");
    out.rest = c->mesh;
    out.restName = a.model.spec().describe();
    if (a.fromClip()) {
        ClipChoice choice;
        try {
            choice = a.clip.chooseClip(asset, c);
        } catch (const std::invalid_argument& e) {
            // Retargeting's words do not say which file could not be put on MODEL.
            const std::string what = e.what();
            if (a.clip.anim.empty() || what.find(a.clip.anim) != std::string::npos) throw;
            throw std::invalid_argument(a.clip.anim + ": " + what);
        }
        try {
            out.examples = meshik::examplesFromClip(c, choice.clip, a.exampleTimes, a.clip.loop, methodFromId(a.method));
        } catch (const std::invalid_argument& e) {
            // The clip does not fit MODEL's skeleton: say which file it came from.
            throw std::invalid_argument(choice.from + ": " + e.what());
        }
        return out;
    }
    std::vector<Pose> poses;
    for (const std::string& path : a.examplePoses) poses.push_back(readPose(path, c->skeleton));
    out.examples = meshik::examplesFromPoses(c, poses, a.examplePoses, methodFromId(a.method));
    return out;
}

void run(const MeshIkArgs& a) {
    const bool fromFiles = !a.rest.empty();
    if (fromFiles && a.examples.empty())
        throw CLI::ValidationError("--examples", "--rest needs its examples: --examples E1.obj E2.obj ...");
    if (fromFiles && !a.examplePoses.empty())
        throw CLI::ValidationError("--example-poses",
                                   "give either --rest with --examples, or MODEL with --example-poses");
    if (fromFiles && (!a.model.model.empty() || !a.model.skel.empty() || !a.model.mesh.empty()))
        throw CLI::ValidationError("--rest", "--rest and --examples replace MODEL: give one or the other");
    if (!fromFiles && !a.examples.empty())
        throw CLI::ValidationError("--examples",
                                   "--examples are OBJ files with the connectivity of a --rest mesh: give --rest");
    if (a.fromClip() && (fromFiles || !a.examplePoses.empty()))
        throw CLI::ValidationError("--example-times", "frames of a clip replace --rest/--examples and --example-poses: "
                                                      "give one source of examples");
    if (a.fromClip() && a.exampleTimes.empty())
        throw CLI::ValidationError("--example-times",
                                   "--anim and --clip need --example-times T1 T2 ...: the clip times (seconds) of the examples");
    if (!fromFiles && a.examplePoses.empty() && !a.fromClip())
        throw CLI::ValidationError("meshik",
                                   "give --rest REST.obj --examples E1.obj ..., or MODEL --example-poses P1.pose ..., or "
                                   "MODEL --anim FILE --example-times T1 T2 ...");

    const auto start = Clock::now();
    const Examples in = loadExamples(a);
    const int n = in.rest.vertexCount();
    const std::vector<meshik::HandleLine> handles = meshik::readHandles(a.handles, n);
    std::vector<meshik::VertexLine> frozenLines;
    if (!a.freeze.empty()) frozenLines = meshik::readVertexList(a.freeze, n);
    std::unordered_map<int, int> handleLine;
    for (const auto& h : handles) handleLine[h.vertex] = h.line;
    for (const auto& f : frozenLines) {
        const auto it = handleLine.find(f.vertex);
        if (it != handleLine.end())
            throw InputError(a.freeze, f.line,
                             "vertex " + std::to_string(f.vertex) + " is also a handle (" + a.handles + ":" +
                                 std::to_string(it->second) + "): a frozen vertex cannot move");
    }
    const double loadSeconds = secondsSince(start);

    auto t = Clock::now();
    auto space = std::make_shared<const meshik::FeatureSpace>(in.rest.positions, in.rest.triangles, in.examples);
    const double precomputeSeconds = secondsSince(t);

    meshik::MeshIkSolver solver(space);
    std::vector<int> handleVertices, frozen;
    std::vector<Vec3> targets;
    for (const auto& h : handles) {
        handleVertices.push_back(h.vertex);
        targets.push_back(h.target);
    }
    for (const auto& f : frozenLines) frozen.push_back(f.vertex);
    t = Clock::now();
    solver.setConstraints(handleVertices, frozen);
    const double factorSeconds = secondsSince(t);

    t = Clock::now();
    solver.startFromBestExample(targets);
    meshik::SolveOptions options;
    options.maxIterations = a.iterations;
    const meshik::SolveReport report = solver.solve(targets, options);
    const double solveSeconds = secondsSince(t);
    const double totalSeconds = secondsSince(start);

    writeObj(a.output, solver.positions(), in.rest.triangles,
             "marionette meshik of " + in.restName + " with " + std::to_string(in.examples.size()) + " examples");

    if (a.json) {
        nlohmann::ordered_json j;
        j["output"] = a.output;
        j["vertices"] = n;
        j["handles"] = handles.size();
        j["frozen"] = frozen.size();
        j["anchors"] = solver.regions().anchors.size();
        j["examples"] = space->exampleNames();
        j["weights"] = std::vector<double>(solver.weights().begin(), solver.weights().end());
        j["iterations"] = report.iterations;
        j["converged"] = report.converged;
        j["residual"] = report.residual;
        j["energy"] = report.energy;
        j["time"] = totalSeconds;
        j["timings"] = {{"load_s", loadSeconds},
                        {"precompute_s", precomputeSeconds},
                        {"factorize_s", factorSeconds},
                        {"solve_s", solveSeconds}};
        std::printf("%s\n", j.dump(2).c_str());
        return;
    }
    std::printf("wrote %s: %d vertices, %zu handles, %zu frozen; weights", a.output.c_str(), n, handles.size(),
                frozen.size());
    for (double w : solver.weights()) std::printf(" %.4f", w);
    std::printf("; %d iterations%s, residual %.3g, %.3f s\n", report.iterations,
                report.converged ? "" : " (not converged)", report.residual, totalSeconds);
}

}  // namespace

void addMeshIkCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("meshik",
                                   "Mesh-based IK: pose a mesh by moving a few vertices, shapes learned from examples");
    auto a = std::make_shared<MeshIkArgs>();
    a->model.add(*cmd, false);
    cmd->add_option("--rest", a->rest, "Rest mesh (.obj): the reference of the examples (instead of MODEL)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--examples", a->examples,
                    "Example meshes (.obj), each with the rest mesh's vertices and triangles")
        ->expected(1, -1);
    cmd->add_option("--example-poses", a->examplePoses,
                    "Poses of MODEL (.pose) whose skinned meshes are the examples (instead of --rest/--examples)")
        ->expected(1, -1);
    cmd->add_option("--anim", a->clip.anim,
                    "Examples from frames of a clip: a .keys, BVH, glTF or other file with clips (a clip made for "
                    "another skeleton is retargeted onto MODEL by joint names), sampled at --example-times");
    cmd->add_option("--clip", a->clip.clip,
                    "Which clip of --anim's file (or of MODEL's own), by name or index (default: the first)");
    cmd->add_option("--example-times", a->exampleTimes,
                    "Clip times in seconds whose frames are the examples (instead of --rest/--examples or --example-poses)")
        ->expected(1, -1)
        ->check(CLI::Validator(
            [](std::string& v) {
                try {
                    return std::isfinite(std::stod(v)) ? std::string()
                                                       : "--example-times must be finite numbers of seconds";
                } catch (const std::exception&) {
                    return std::string("--example-times must be numbers of seconds");
                }
            },
            "SECONDS"));
    cmd->add_flag("--loop", a->clip.loop,
                  "Past the clip's end, start over (default: hold the last key, and the first before 0)");
    addMethodOption(*cmd, a->method, "Skinning method for --example-poses and --example-times");
    cmd->add_option("--handles", a->handles,
                    "Handles: one 'VERTEX X Y Z' line each (0-based vertex, target; # comments)")
        ->required();
    cmd->add_option("--freeze", a->freeze, "Vertices to hold where they are (0-based indices; # comments)");
    cmd->add_option("--iterations", a->iterations, "Most Gauss-Newton iterations")
        ->capture_default_str()
        ->check(CLI::Range(0, 10000));
    cmd->add_flag("--json", a->json, "Print the weights, iterations, residual and time as JSON");
    cmd->add_option("-o,--output", a->output, "Output .obj (the rest mesh's vertex order, 9 significant digits)")
        ->required();
    cmd->final_callback([a] { run(*a); });
}

}  // namespace marionette::cli
