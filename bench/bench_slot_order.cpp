// The packing's two slot orders on the same characters, in the same run: mesh order (a block's
// outputs contiguous) against vertices ordered by joint set (fewer palette joints a block, each
// lane's result stored to its own place). PackedSkin's Auto picks one by an estimated cost;
// this measures what each costs (docs/performance.md, "Slots by joint set").
//   bench_slot_order                         Model1 and the random 13,336 x 4 rig, LBS and DQS
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/rig/mesh.hpp"
#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/random_rig.hpp"

using namespace marionette;

namespace {

struct Problem {
    std::vector<Vec3> positions, normals;
    SkinWeights weights;
    AffineList transforms;
};

// 0: the random 13,336-vertex, 4-influence, 18-joint rig of bench skin; 1: Model1, every joint
// turned (all its influences matter).
const Problem& problem(int which) {
    static std::unique_ptr<Problem> problems[2];
    auto& p = problems[which];
    if (p) return *p;
    p = std::make_unique<Problem>();
    if (which == 0) {
        RandomRig r = makeRandomRig(13336, 4, 18, 1);
        *p = {std::move(r.positions), std::move(r.normals), std::move(r.weights), std::move(r.skinTransforms)};
    } else {
        const CharacterPtr c = loadCharacter(AssetSpec::fromArgument(std::string(MARIONETTE_COURSE_DATA) + "/Model1"));
        p->positions = c->mesh.positions;
        vertexNormals(c->mesh.positions, c->mesh.triangles, p->normals);
        p->weights = c->weights;
        Pose pose = Pose::rest(c->skeleton);
        for (int j = 0; j < pose.size(); ++j) setJointEuler(c->skeleton, pose, j, Vec3(0.3f, -0.2f + 0.05f * j, 0.4f));
        AffineList world;
        forwardKinematics(c->skeleton, pose, world);
        skinningTransforms(world, c->inverseBinds, p->transforms);
    }
    return *p;
}

// args: rig (0 random, 1 Model1), order (0 mesh order, 1 by joint set), method (0 LBS, 1 DQS)
void SlotOrder(benchmark::State& state) {
    const Problem& pb = problem(static_cast<int>(state.range(0)));
    const auto order = state.range(1) ? PackedSkin::SlotOrder::ByJointSet : PackedSkin::SlotOrder::MeshOrder;
    const PackedSkin packed(pb.positions, pb.normals, pb.weights, order);
    const BlendKind blend = state.range(2) ? BlendKind::DualQuaternion : BlendKind::LinearBlend;
    ThreadPool pool(1);
    SkinOptions opt;
    opt.pool = &pool;
    std::vector<Vec3> pos(pb.positions.size()), nor(pb.positions.size());
    for (auto _ : state) {
        skinPacked(packed, blend, pb.transforms, pos, nor, opt);
        benchmark::DoNotOptimize(pos.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pb.positions.size()));
    state.counters["ns_per_vertex"] = benchmark::Counter(static_cast<double>(state.iterations()) * pb.positions.size(),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(SlotOrder)
    ->ArgNames({"model1", "by_joint_set", "dqs"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
