// `marionette bench skin ...` and `marionette bench load MODEL`: timings of the skinning
// kernels (against a plain scalar loop on the same data, in the same run) and of loading
// a character. Numbers are medians over repeated runs; the best run is reported too.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/huge_pages.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/random_rig.hpp"
#include "core/skinning/scalar_skinning.hpp"
#include "core/skinning/skinning_method.hpp"
#include "core/skinning/stream_triad.hpp"

namespace marionette::cli {

namespace {

struct SkinArgs {
    int vertices = 13336;
    int influences = 4;
    int joints = 18;
    int threads = 1;
    bool positionsOnly = false;
    std::string method = "lbs";
    std::string simd = "best";
    std::string model;
    double minTime = 0.5;
    unsigned seed = 1;
    bool json = false;
};

struct LoadArgs {
    std::vector<std::string> models;
    int repeat = 30;
    bool json = false;
};

// Times f over and over for about `minTime` seconds (at least 5 runs, after one warm-up)
// and returns the median and best seconds per run.
template <class F>
std::pair<double, double> timeRuns(double minTime, F&& f) {
    using Clock = std::chrono::steady_clock;
    f();
    std::vector<double> runs;
    const auto start = Clock::now();
    while (runs.size() < 5 || std::chrono::duration<double>(Clock::now() - start).count() < minTime) {
        const auto t0 = Clock::now();
        f();
        runs.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(runs.begin(), runs.end());
    return {runs[runs.size() / 2], runs.front()};
}

SimdLevel parseSimd(const std::string& name) {
    for (SimdLevel l : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512})
        if (name == simdLevelName(l)) {
            if (!simdLevelSupported(l)) throw std::invalid_argument("--simd " + name + ": this CPU does not have it");
            return l;
        }
    return bestSimdLevel();
}

// A real character under a fixed pseudo-random pose (every joint turned up to 0.8 rad),
// and the same data as a plain rig for the baseline loop.
CharacterPtr characterRig(const std::string& model, unsigned seed, RandomRig& rig) {
    const CharacterPtr c = loadCharacter(AssetSpec::fromArgument(model));
    rig.positions = c->mesh.positions;
    vertexNormals(c->mesh.positions, c->mesh.triangles, rig.normals);
    rig.weights = c->weights;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> angle(-0.8f, 0.8f);
    Pose pose = Pose::rest(c->skeleton);
    for (int j = 0; j < pose.size(); ++j) setJointEuler(c->skeleton, pose, j, Vec3(angle(rng), angle(rng), angle(rng)));
    AffineList world;
    forwardKinematics(c->skeleton, pose, world);
    skinningTransforms(world, c->inverseBinds, rig.skinTransforms);
    return c;
}

void runSkin(const SkinArgs& a) {
    const SkinningMethod& method = methodFromId(a.method);
    const SimdLevel simd = parseSimd(a.simd);
    RandomRig rig;
    CharacterPtr character;
    if (a.model.empty()) {
        rig = makeRandomRig(a.vertices, a.influences, a.joints, a.seed);
        character = characterFromRig(rig, a.joints);
    } else {
        character = characterRig(a.model, a.seed, rig);
    }
    const std::string what = a.model.empty() ? "random" : character->name;
    const int joints = character->skeleton.size();
    const int vertices = rig.weights.vertexCount();
    const double meanInfluences = vertices ? double(rig.weights.joints.size()) / vertices : 0.0;
    const int maxInfluences = rig.weights.maxInfluences();
    const bool normals = !a.positionsOnly;

    // Through the method table, as the viewer and `pose` run it: the first call builds the
    // character's packed skin (the warm-up), the timed ones reuse it.
    ThreadPool pool(a.threads);
    SkinOptions opt;
    opt.pool = &pool;
    opt.simd = simd;
    // The outputs in huge pages where granted, as the packed skin's arrays and the floor's
    // buffers are (huge_pages.hpp): a caller's own buffers may be in 4 KiB pages, and the
    // kernel then writes them somewhat slower than this.
    std::vector<Vec3> pos, nor;
    reserveInHugePages(pos, static_cast<std::size_t>(vertices));
    pos.resize(static_cast<std::size_t>(vertices));
    if (normals) {
        reserveInHugePages(nor, static_cast<std::size_t>(vertices));
        nor.resize(static_cast<std::size_t>(vertices));
    }
    const auto [fastMedian, fastBest] = timeRuns(a.minTime, [&] {
        method.skin({*character, rig.skinTransforms, {}}, {pos, nor}, opt);
    });
    const auto [baseMedian, baseBest] = timeRuns(a.minTime, [&] {
        skinLinearBlendScalar(rig.positions, rig.normals, rig.weights, rig.skinTransforms, pos, normals ? &nor : nullptr);
    });
    // The memory floor, in the same run: STREAM's triad on as many bytes as one call moves,
    // on the same threads; the floor is those bytes at that bandwidth.
    const std::size_t bytes = packedSkin(*character)->bytesPerCall(normals, std::string(method.id) == "lbs");
    const TriadResult triad = measureTriad(bytes, pool, a.threads, a.minTime);
    const double floorSeconds = static_cast<double>(bytes) / triad.bytesPerSecond;
    const double ns = 1e9 / std::max(vertices, 1);
    std::printf("bench skin: %s, %s, %s: %d vertices, %.2f influences (max %d), %d joints, %d thread%s, %s\n",
                what.c_str(), method.id, normals ? "positions+normals" : "positions only", vertices,
                meanInfluences, maxInfluences, joints, a.threads, a.threads == 1 ? "" : "s", simdLevelName(simd));
    std::printf("  %-9s %8.3f ns/vertex median, %8.3f best\n", method.id, fastMedian * ns, fastBest * ns);
    std::printf("  %-9s %8.3f ns/vertex median, %8.3f best (plain scalar LBS loop, 1 thread)\n", "baseline",
                baseMedian * ns, baseBest * ns);
    std::printf("  floor     %8.3f ns/vertex: %.1f bytes a vertex at %.1f GB/s (STREAM triad on %.1f MB, %d thread%s)\n",
                floorSeconds * ns, static_cast<double>(bytes) / std::max(vertices, 1), triad.bytesPerSecond / 1e9,
                static_cast<double>(triad.bytes) / 1e6, a.threads, a.threads == 1 ? "" : "s");
    std::printf("  ratio     %8.3fx the baseline's time, %.3fx the floor\n", fastMedian / baseMedian, fastMedian / floorSeconds);
    if (a.json)
        std::printf(
            "{\"method\":\"%s\",\"ns_per_vertex\":%.4f,\"best_ns_per_vertex\":%.4f,\"baseline_ns_per_vertex\":%.4f,"
            "\"baseline_best_ns_per_vertex\":%.4f,\"ratio\":%.4f,\"vertices\":%d,\"influences\":%d,"
            "\"mean_influences\":%.3f,\"joints\":%d,\"threads\":%d,\"normals\":%s,\"simd\":\"%s\",\"model\":\"%s\","
            "\"floor_ns_per_vertex\":%.4f,\"floor_ratio\":%.4f,\"bytes_per_vertex\":%.2f,\"bandwidth_gbs\":%.3f,"
            "\"best_bandwidth_gbs\":%.3f}\n",
            method.id, fastMedian * ns, fastBest * ns, baseMedian * ns, baseBest * ns,
            fastMedian / baseMedian, vertices, maxInfluences, meanInfluences, joints, a.threads,
            normals ? "true" : "false", simdLevelName(simd), a.model.empty() ? "" : what.c_str(), floorSeconds * ns,
            fastMedian / floorSeconds, static_cast<double>(bytes) / std::max(vertices, 1), triad.bytesPerSecond / 1e9,
            triad.bestBytesPerSecond / 1e9);
}

void runLoad(const LoadArgs& a) {
    // Several models are timed in turns (one load of each per round), so that they share
    // whatever the machine is doing; the first is the baseline of the ratios.
    std::vector<AssetSpec> specs;
    std::vector<CharacterPtr> loaded;
    for (const std::string& m : a.models) {
        specs.push_back(AssetSpec::fromArgument(m));
        loaded.push_back(loadCharacter(specs.back()));  // also the warm-up: the files are in the page cache afterwards
    }
    std::vector<std::vector<double>> runs(specs.size());
    for (int i = 0; i < a.repeat; ++i)
        for (std::size_t k = 0; k < specs.size(); ++k) {
            const auto t0 = std::chrono::steady_clock::now();
            loaded[k] = loadCharacter(specs[k]);
            runs[k].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
    for (std::size_t k = 0; k < specs.size(); ++k) {
        auto& r = runs[k];
        std::sort(r.begin(), r.end());
        const CharacterPtr& c = loaded[k];
        std::printf("bench load: %s (%d joints, %d vertices, %d triangles): %.3f ms median, %.3f best, %d runs",
                    specs[k].describe().c_str(), c->skeleton.size(), c->mesh.vertexCount(), c->mesh.triangleCount(),
                    r[r.size() / 2], r.front(), a.repeat);
        if (k > 0) std::printf(", %.3fx the first's time", r[r.size() / 2] / runs[0][runs[0].size() / 2]);
        std::printf("\n");
    }
    if (a.json)
        for (std::size_t k = 0; k < specs.size(); ++k)
            std::printf("{\"model\":\"%s\",\"ms\":%.4f,\"best_ms\":%.4f,\"runs\":%d}\n", loaded[k]->name.c_str(),
                        runs[k][runs[k].size() / 2], runs[k].front(), a.repeat);
}

}  // namespace

void addBenchCommand(CLI::App& app) {
    auto* bench = app.add_subcommand("bench", "Time the skinning kernels and the loaders");
    bench->require_subcommand(1);

    auto* skinCmd = bench->add_subcommand("skin", "Time a skinning kernel against the plain scalar LBS loop");
    auto s = std::make_shared<SkinArgs>();
    skinCmd->add_option("--vertices,-n", s->vertices, "Random mesh size")->check(CLI::Range(1, 100000000))->capture_default_str();
    skinCmd->add_option("--influences,-k", s->influences, "Joints per vertex (random data)")->check(CLI::Range(1, 1024))->capture_default_str();
    skinCmd->add_option("--joints,-j", s->joints, "Joints in the random rig")->check(CLI::Range(1, 1000000))->capture_default_str();
    skinCmd->add_option("--threads,-t", s->threads, "Threads for the fast kernel")->check(CLI::Range(1, 1024))->capture_default_str();
    skinCmd->add_flag("--positions-only", s->positionsOnly, "Skin positions only (default: positions and normals)");
    addMethodOption(*skinCmd, s->method);
    skinCmd->add_option("--simd", s->simd, "Instruction set: sse2, avx2, avx512 or best")
        ->check(CLI::IsMember({"best", "sse2", "avx2", "avx512"}))->capture_default_str();
    skinCmd->add_option("--model", s->model, "A real character (prefix or built-in name) instead of random data");
    skinCmd->add_option("--min-time", s->minTime, "Seconds to repeat each measurement")->check(CLI::Range(0.0, 600.0))->capture_default_str();
    skinCmd->add_option("--seed", s->seed, "Random data seed")->capture_default_str();
    skinCmd->add_flag("--json", s->json, "End with one JSON line");
    skinCmd->final_callback([s] { runSkin(*s); });

    auto* loadCmd = bench->add_subcommand("load", "Time loading characters (any format; several are timed in turns)");
    auto l = std::make_shared<LoadArgs>();
    loadCmd->add_option("MODEL", l->models, "Characters: course prefixes, .glb/.gltf/.fbx/... files or built-in names; "
                                            "the first is the baseline")->required();
    loadCmd->add_option("--repeat", l->repeat, "Timed loads")->check(CLI::Range(1, 100000))->capture_default_str();
    loadCmd->add_flag("--json", l->json, "End with one JSON line");
    loadCmd->final_callback([l] { runLoad(*l); });
#ifdef MARIONETTE_HAVE_RENDER
    addBenchSceneCommand(*bench);  // `bench scene` (bench_scene_command.cpp): needs the renderer
#endif
}

}  // namespace marionette::cli
