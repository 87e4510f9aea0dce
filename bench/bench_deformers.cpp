// The deformers of issue 14 against the LBS kernel, in the same run, on rigs with a real
// surface (CoR's centers and delta mush's smoothing need one): the course's Model1 and a
// closed tube of a million vertices with 4 influences a vertex and 18 joints; and Model1
// with its vertices ordered by joint set (Model1bySet), whose blocks' palettes hold ~6
// joints instead of ~16, as PackedSkin's own regrouping will give them. Items are
// vertices: items_per_second is vertices a second (ns/vertex = 1e9 / that).
//
//   bench_deformers --benchmark_filter='Skin/.*/Model1'      every method on Model1
//   bench_deformers --benchmark_filter='CorOverLbs'           CoR / LBS, fastest calls, alternating
//   bench_deformers --benchmark_filter='CorPrecompute'        CoR's precomputation, 1 and 2 threads
//   bench_deformers --benchmark_filter='Psd'                  LBS with 8 pose-space examples
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/psd/pose_space_deformer.hpp"
#include "core/skinning/cor_centers.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/skinning_method.hpp"
#include "core/skinning/tube_rig.hpp"

using namespace marionette;

namespace {

enum Rig { kModel1, kTube1M, kModel1BySet };
const char* const kRigNames[] = {"Model1", "tube1M", "Model1bySet"};

// The same character with its vertices renumbered so that vertices with the same set of
// joints are neighbours (triangles remapped; the parts and texture coordinates, which no
// deformer reads, dropped): each 16-vertex block then blends few joints.
CharacterPtr orderedByJointSet(const Character& c) {
    const int n = c.mesh.vertexCount();
    std::vector<std::vector<std::uint32_t>> sets(n);
    for (int v = 0; v < n; ++v) {
        sets[v].assign(c.weights.joints.begin() + c.weights.offsets[v], c.weights.joints.begin() + c.weights.offsets[v + 1]);
        std::sort(sets[v].begin(), sets[v].end());
    }
    std::vector<int> order(n);
    for (int v = 0; v < n; ++v) order[v] = v;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sets[a] < sets[b]; });
    auto out = std::make_shared<Character>();
    out->name = c.name + " by joint set";
    out->skeleton = c.skeleton;
    out->inverseBinds = c.inverseBinds;
    std::vector<std::uint32_t> newIndex(n);
    for (int i = 0; i < n; ++i) {
        const int v = order[i];
        newIndex[v] = static_cast<std::uint32_t>(i);
        out->mesh.positions.push_back(c.mesh.positions[v]);
        std::vector<std::pair<std::uint32_t, float>> row;
        for (std::uint32_t k = c.weights.offsets[v]; k < c.weights.offsets[v + 1]; ++k) row.emplace_back(c.weights.joints[k], c.weights.weights[k]);
        out->weights.addRow(row);
    }
    for (const Triangle& t : c.mesh.triangles) out->mesh.triangles.push_back({newIndex[t[0]], newIndex[t[1]], newIndex[t[2]]});
    return out;
}

CharacterPtr rig(Rig which) {
    static std::map<Rig, CharacterPtr> rigs;
    auto& c = rigs[which];
    if (c) return c;
    if (which == kModel1) {
        c = loadCharacter(AssetSpec::fromArgument(std::string(MARIONETTE_COURSE_DATA) + "/Model1"));
    } else if (which == kModel1BySet) {
        c = orderedByJointSet(*rig(kModel1));
    } else {
        TubeRigSpec spec;
        spec.joints = 18;
        spec.influences = 4;
        spec.falloff = 0.6f;
        spec.rings = 2000;  // 1,000,000 vertices, triangles about 3:1
        spec.sides = 500;
        c = makeTubeRig(spec);
    }
    return c;
}

ThreadPool& pool(int threads) {
    static std::map<int, std::unique_ptr<ThreadPool>> pools;
    auto& p = pools[threads];
    if (!p) p = std::make_unique<ThreadPool>(threads);
    return *p;
}

// A pose that bends and twists every joint a little.
AffineList posedTransforms(const Character& c) {
    Pose pose = Pose::rest(c.skeleton);
    for (int j = 1; j < c.skeleton.size(); ++j)
        setJointEuler(c.skeleton, pose, j, Vec3(0.3f * std::sin(float(j)), 0.25f, -0.2f * std::cos(float(j))));
    AffineList world, m;
    forwardKinematics(c.skeleton, pose, world);
    skinningTransforms(world, c.inverseBinds, m);
    return m;
}

// args: threads, normals (0/1)
void skin(benchmark::State& state, const SkinningMethod* method, Rig which) {
    const CharacterPtr c = rig(which);
    const AffineList m = posedTransforms(*c);
    SkinOptions options;
    options.pool = &pool(static_cast<int>(state.range(0)));
    options.maxThreads = static_cast<int>(state.range(0));
    std::vector<Vec3> positions(c->mesh.positions.size()), normals(state.range(1) ? positions.size() : 0);
    if (method->prepare) method->prepare(*c);  // the per-character data, once, outside the timing
    method->skin({*c, m, {}}, {positions, normals}, options);
    for (auto _ : state) {
        method->skin({*c, m, {}}, {positions, normals}, options);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(positions.size()));
    // The share of blocks with a palette, which LBS and CoR read instead of their rows.
    const auto packed = packedSkin(*c);
    state.counters["palette_blocks"] = double(packed->paletteBlockCount()) / packed->blockCount();
    // Their mean size (P), which sets the share of the per-block fixed work.
    state.counters["palette_joints"] = double(packed->paletteJoints().size()) / std::max(1, packed->paletteBlockCount());
}

// The pose above with two joints turned 100 degrees more about opposite directions of one
// axis: their quaternions' dot is negative whatever their signs. CoR's kernel takes its path
// with per-lane hemisphere signs only where two such joints share a vertex (kernel_args.hpp,
// corOneHemisphere), which the first and last joints do not on these rigs.
AffineList posedWithFlips(const Character& c) {
    AffineList m = posedTransforms(c);
    const int a = 1, b = c.skeleton.size() - 1;
    m[a].linear() = (Eigen::AngleAxisf(1.75f, Vec3::UnitX()) * Quat(m[a].linear())).toRotationMatrix();
    m[b].linear() = (Eigen::AngleAxisf(-1.75f, Vec3::UnitX()) * Quat(m[b].linear())).toRotationMatrix();
    return m;
}

// The pose above with joint j turned 2.1 j radians more about x: joints 1 and 2 apart are
// 2.1 and 4.2 radians apart, and where three such joints share vertices no choice of signs
// keeps their quaternions' dots >= 0, so CoR's kernel takes its path with per-lane signs.
AffineList posedWithSharedFlips(const Character& c) {
    AffineList m = posedTransforms(c);
    for (int j = 1; j < c.skeleton.size(); ++j)
        m[j].linear() = (Eigen::AngleAxisf(2.1f * j, Vec3::UnitX()) * Quat(m[j].linear())).toRotationMatrix();
    return m;
}

// Whether CoR's kernel needs per-lane signs for M: as fast_skinning.cpp decides it, each
// joint turned to the hemisphere of the one the walk of the shared pairs reaches it from
// (cor_centers.hpp), then every pair checked.
bool corNeedsSigns(const AffineList& m, const std::vector<std::int32_t>& pairs) {
    std::vector<Quat> q;
    for (const Affine& t : m) q.emplace_back(t.linear());
    std::vector<bool> reached(q.size(), false);
    for (std::size_t i = 0; i + 1 < pairs.size(); i += 2) {
        const int a = pairs[i], b = pairs[i + 1];
        reached[a] = true;
        if (reached[b]) {
            if (q[a].dot(q[b]) < 0) return true;
        } else {
            if (q[a].dot(q[b]) < 0) q[b].coeffs() = -q[b].coeffs();
            reached[b] = true;
        }
    }
    return false;
}

// Whether some pair of M_j's rotations has a negative quaternion dot with any signs (each
// turned to joint 0's hemisphere, then every pair), whether they share a vertex or not.
bool weightsCanFlip(const AffineList& m) {
    std::vector<Quat> q;
    for (const Affine& t : m) {
        Quat r(t.linear());
        if (!q.empty() && r.dot(q[0]) < 0) r.coeffs() = -r.coeffs();
        q.push_back(r);
    }
    for (const Quat& x : q)
        for (const Quat& y : q)
            if (x.dot(y) < 0) return true;
    return false;
}

// CoR against LBS on a loaded machine: the two calls alternate, each timed alone, and
// each method keeps its fastest call (the one no other process interrupted), so that both
// see the same minutes of load; `ratio` is CoR's fastest over LBS's (args: threads; flips:
// 0 posedTransforms, 1 posedWithFlips, 2 posedWithSharedFlips; counters: flips, whether
// some pair of joints is antipodal, and signs, whether CoR's kernel reads per-lane signs).
void CorOverLbs(benchmark::State& state, Rig which) {
    const CharacterPtr c = rig(which);
    const AffineList m = state.range(1) == 2 ? posedWithSharedFlips(*c) : state.range(1) ? posedWithFlips(*c) : posedTransforms(*c);
    state.counters["flips"] = weightsCanFlip(m);
    state.counters["signs"] = corNeedsSigns(m, corData(*c)->sharedJointPairs);
    SkinOptions options;
    options.pool = &pool(static_cast<int>(state.range(0)));
    options.maxThreads = static_cast<int>(state.range(0));
    std::vector<Vec3> positions(c->mesh.positions.size()), normals(positions.size());
    const SkinningMethod* methods[] = {findSkinningMethod("lbs"), findSkinningMethod("cor")};
    double fastest[2] = {1e30, 1e30};
    for (const SkinningMethod* method : methods)
        if (method->prepare) method->prepare(*c);
    for (auto _ : state)
        for (int k = 0; k < 2; ++k) {
            const auto start = std::chrono::steady_clock::now();
            methods[k]->skin({*c, m, {}}, {positions, normals}, options);
            benchmark::DoNotOptimize(positions.data());
            benchmark::ClobberMemory();
            fastest[k] = std::min(fastest[k], std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        }
    state.counters["lbs_us"] = fastest[0];
    state.counters["cor_us"] = fastest[1];
    state.counters["ratio"] = fastest[1] / fastest[0];
}

// CoR's precomputation on Model1 (13,336 vertices), timed from nothing each time.
void CorPrecompute(benchmark::State& state) {
    const CharacterPtr c = rig(kModel1);
    CorOptions options;
    options.pool = &pool(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        CorCenters centers = computeCorCenters(c->mesh, c->weights, options);
        benchmark::DoNotOptimize(centers.centers.data());
    }
    state.SetItemsProcessed(state.iterations() * c->mesh.vertexCount());
}

// Eight sculpted examples, each bending joint e a little and pushing the surface out near
// it (local sculpts, as an artist makes them), or everywhere (`dense` 1: every vertex in
// every example, the worst case for the vertex count), or everywhere by an amount that
// varies over the surface (`dense` 2: a sine of the position, so that neighbouring
// vertices get different corrections and no block's rows are uniform).
std::shared_ptr<const PoseSpaceDeformer> eightExamples(Rig which, int dense) {
    static std::map<std::pair<Rig, int>, std::shared_ptr<const PoseSpaceDeformer>> made;
    auto& psd = made[{which, dense}];
    if (psd) return psd;
    const CharacterPtr c = rig(which);
    const Bounds bounds = boundsOf(c->mesh.positions);
    std::vector<PsdExample> examples;
    for (int e = 0; e < 8; ++e) {
        const int joint = 1 + e * (c->skeleton.size() - 2) / 8;
        PsdExample ex;
        ex.pose = Pose::rest(c->skeleton);
        setJointEuler(c->skeleton, ex.pose, joint, Vec3(0.4f, 0.1f * e, 0.2f));
        AffineList world, m;
        forwardKinematics(c->skeleton, ex.pose, world);
        skinningTransforms(world, c->inverseBinds, m);
        skinCharacter(*findSkinningMethod("lbs"), *c, m, ex.target);
        const Vec3 center = world[joint].translation();
        const float reach = 0.1f * 2.0f * bounds.radius();
        for (std::size_t v = 0; v < ex.target.size(); ++v) {
            const float d = (ex.target[v] - center).norm();
            const Vec3 p = c->mesh.positions[v] / reach;
            const float wave = std::sin(10.0f * (p.x() + 2.0f * p.y() + 3.0f * p.z()) + float(e));
            const float amount = dense == 2 ? 1.0f + 0.5f * wave : 1.0f;
            if (dense || d < reach) ex.target[v] += amount * 0.01f * reach * Vec3(1.0f, 0.5f, 0.25f);
        }
        ex.source = "bench";
        examples.push_back(std::move(ex));
    }
    psd = std::make_shared<const PoseSpaceDeformer>(c, std::move(examples));
    return psd;
}

// The pose the PSD cases skin: every joint but the root turned a little, between the
// examples (each of which bends one joint further), so that every example has a weight.
Pose psdPose(const Character& c) {
    Pose pose = Pose::rest(c.skeleton);
    for (int j = 1; j < c.skeleton.size(); ++j) setJointEuler(c.skeleton, pose, j, Vec3(0.2f, 0.05f, 0.1f));
    return pose;
}

// LBS with eight pose-space examples: the RBF weights, the corrected blocks of the packed
// rest mesh, and the skinning of it (args: dense 0/1/2, eightExamples).
void Psd8(benchmark::State& state, Rig which) {
    const CharacterPtr c = rig(which);
    const auto psd = eightExamples(which, static_cast<int>(state.range(0)));
    const SkinningMethod& lbs = *findSkinningMethod("lbs");
    const Pose pose = psdPose(*c);
    AffineList world, m;
    forwardKinematics(c->skeleton, pose, world);
    skinningTransforms(world, c->inverseBinds, m);
    SkinOptions options;
    options.pool = &pool(1);
    options.maxThreads = 1;
    std::vector<Vec3> positions(c->mesh.positions.size()), normals(positions.size());
    PackedCorrectedRest rest;               // kept between frames, as an Instance keeps it
    psd->correctedRestPacked(lbs, pose, rest);  // builds the corrections, outside the timing
    for (auto _ : state) {
        psd->correctedRestPacked(lbs, pose, rest);
        lbs.skin({*c, m, {}, rest.positions}, {positions, normals}, options);
        benchmark::DoNotOptimize(positions.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(positions.size()));
    state.counters["corrected"] = static_cast<double>(psd->corrections(lbs).vertices.size());
}

// Psd8's corrected rest mesh alone (the RBF weights and the corrected blocks), without the
// skinning, to tell the two apart (args: dense 0/1/2), and how its entries are stored.
void Psd8Rest(benchmark::State& state, Rig which) {
    const CharacterPtr c = rig(which);
    const auto psd = eightExamples(which, static_cast<int>(state.range(0)));
    const SkinningMethod& lbs = *findSkinningMethod("lbs");
    const Pose pose = psdPose(*c);
    PackedCorrectedRest rest;
    psd->correctedRestPacked(lbs, pose, rest);
    for (auto _ : state) {
        psd->correctedRestPacked(lbs, pose, rest);
        benchmark::DoNotOptimize(rest.positions.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c->mesh.positions.size()));
    const auto& corr = psd->corrections(lbs);
    const double uniform = double(corr.uniformExample.size()), bytes = double(corr.byteExample.size()),
                 quantized = double(corr.quantizedExample.size());
    const double entries = std::max(1.0, uniform + bytes + quantized + double(corr.floatExample.size()));
    state.counters["blocks"] = double(corr.blocks.size());
    state.counters["entries_per_block"] = entries / double(std::max<std::size_t>(1, corr.blocks.size()));
    state.counters["uniform"] = uniform / entries;
    state.counters["in_8_bits"] = bytes / entries;
    state.counters["in_16_bits"] = quantized / entries;
}

}  // namespace

// Every method of the table on both rigs, positions and normals, one thread (and two on
// the big rig): a new method is benchmarked with no edit here.
const bool kRegistered = [] {
    for (Rig which : {kModel1, kTube1M, kModel1BySet})
        for (const SkinningMethod* m : skinningMethods()) {
            auto* b = benchmark::RegisterBenchmark(("Skin/" + std::string(m->id) + "/" + kRigNames[which]).c_str(), skin, m, which);
            b->ArgNames({"threads", "normals"})->Args({1, 1});
            if (which == kTube1M) b->Args({2, 1});
            b->Unit(benchmark::kMicrosecond);
        }
    for (Rig which : {kModel1, kTube1M, kModel1BySet}) {
        auto* b = benchmark::RegisterBenchmark(("CorOverLbs/" + std::string(kRigNames[which])).c_str(), CorOverLbs, which);
        b->ArgNames({"threads", "flips"})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond)->MinTime(which == kTube1M ? 3.0 : 1.0);
        if (which == kTube1M) b->Args({2, 0})->Args({2, 1});
        b->Args({1, 2});
        if (which == kTube1M) b->Args({2, 2});
    }
    for (Rig which : {kModel1, kTube1M})
        benchmark::RegisterBenchmark(("Psd8/lbs/" + std::string(kRigNames[which])).c_str(), Psd8, which)
            ->ArgNames({"dense"})
            ->Arg(0)
            ->Arg(1)
            ->Arg(2)
            ->Unit(benchmark::kMicrosecond);
    for (Rig which : {kModel1, kTube1M})
        benchmark::RegisterBenchmark(("Psd8Rest/lbs/" + std::string(kRigNames[which])).c_str(), Psd8Rest, which)
            ->ArgNames({"dense"})
            ->Arg(0)
            ->Arg(1)
            ->Arg(2)
            ->Unit(benchmark::kMicrosecond);
    return true;
}();

BENCHMARK(CorPrecompute)->ArgNames({"threads"})->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
