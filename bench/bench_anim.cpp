// Playback: the sampling job against a plain loop that binary-searches every track (the
// direct evaluation, clip_evaluation.hpp), on the same clips in the same run; and the whole
// frame a player pays for Model1 on one core: sample + forward kinematics + skinning.
//   bench_anim --benchmark_filter=Sample     time per joint per sample (the per_joint counter)
//   bench_anim --benchmark_filter=Frame      one frame of Model1, and its parts
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "core/anim/clip_evaluation.hpp"
#include "core/anim/sampling_job.hpp"
#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/skinning_method.hpp"
#include "core/skinning/thread_pool.hpp"

using namespace marionette;

namespace {

constexpr float kFrameTime = 1.0f / 30;  // keys at 30 a second, as mocap
constexpr float kSeconds = 10;
constexpr float kStep = 1.0f / 60;       // played at 60 frames a second

Skeleton chain(int joints) {
    std::vector<Joint> j(static_cast<std::size_t>(joints));
    for (int i = 1; i < joints; ++i) {
        j[i].parent = (i - 1) / 2;  // a binary tree: depth grows slowly
        j[i].rest.translation = Vec3(0.1f, 0.2f, 0);
    }
    return Skeleton::fromJoints(std::move(j));
}

// Every joint: a rotation key every frame; the root also translates. Keys jittered a little
// so tracks do not share times.
ClipPtr denseClip(int joints, Interpolation how) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> angle(-0.5f, 0.5f), jitter(0, 0.3f * kFrameTime);
    auto clip = std::make_shared<Clip>();
    clip->duration = kSeconds;
    for (int j = 0; j < joints; ++j) {
        JointTrack t;
        t.joint = j;
        for (float time = jitter(rng); time < kSeconds; time += kFrameTime) {
            t.rotation.times.push_back(time);
            t.rotation.values.push_back(quatFromEulerXYZ(Vec3(angle(rng), angle(rng), angle(rng))));
            t.rotation.interpolation.push_back(how);
            if (j == 0) {
                t.translation.times.push_back(time);
                t.translation.values.emplace_back(angle(rng), 1 + angle(rng), angle(rng));
                t.translation.interpolation.push_back(how);
            }
        }
        clip->tracks.push_back(std::move(t));
    }
    return clip;
}

struct Case {
    Skeleton skeleton;
    ClipPtr clip;
};

const Case& testCase(int joints, Interpolation how) {
    static std::map<std::pair<int, int>, std::unique_ptr<Case>> cases;
    auto& c = cases[{joints, static_cast<int>(how)}];
    if (!c) c = std::make_unique<Case>(Case{chain(joints), denseClip(joints, how)});
    return *c;
}

// Seconds per joint per sample (printed as e.g. "12.3n": nanoseconds).
void report(benchmark::State& state, int joints) {
    state.counters["per_joint"] =
        benchmark::Counter(double(state.iterations()) * joints, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// args: joints, interpolation
void BM_SampleJob(benchmark::State& state) {
    const int joints = static_cast<int>(state.range(0));
    const Case& c = testCase(joints, static_cast<Interpolation>(state.range(1)));
    ClipSampler sampler(c.clip, c.skeleton);
    Pose pose;
    float t = 0;
    for (auto _ : state) {
        sampler.sample(t, pose);
        benchmark::DoNotOptimize(pose.local.data());
        t += kStep;
        if (t >= kSeconds) t -= kSeconds;
    }
    report(state, joints);
}

void BM_SamplePlainLoop(benchmark::State& state) {
    const int joints = static_cast<int>(state.range(0));
    const Case& c = testCase(joints, static_cast<Interpolation>(state.range(1)));
    Pose pose;
    float t = 0;
    for (auto _ : state) {
        evaluateClip(*c.clip, c.skeleton, t, pose);
        benchmark::DoNotOptimize(pose.local.data());
        t += kStep;
        if (t >= kSeconds) t -= kSeconds;
    }
    report(state, joints);
}

// The least a plain loop can do for linear keys: a binary search per channel, then Eigen's
// lerp and slerp on the two keys (no segment built, no cursor).
void BM_SampleNaiveLinear(benchmark::State& state) {
    const int joints = static_cast<int>(state.range(0));
    const Case& c = testCase(joints, Interpolation::Linear);
    Pose pose = Pose::rest(c.skeleton);
    float t = 0;
    const auto around = [](const std::vector<float>& times, float time, int& i, float& u) {
        i = segmentIndex(times, time);
        if (i + 1 >= static_cast<int>(times.size()) || time <= times[i]) {
            u = 0;
            if (i + 1 >= static_cast<int>(times.size())) --i, u = 1;
            return;
        }
        u = (time - times[i]) / (times[i + 1] - times[i]);
    };
    for (auto _ : state) {
        for (const JointTrack& track : c.clip->tracks) {
            int i;
            float u;
            around(track.rotation.times, t, i, u);
            const auto& r = track.rotation.values;
            pose[track.joint].rotation = i < 0 ? r[0] : r[i].slerp(u, r[i + 1]);
            if (!track.translation.empty()) {
                around(track.translation.times, t, i, u);
                const auto& v = track.translation.values;
                pose[track.joint].translation = i < 0 ? v[0] : Vec3(v[i] + u * (v[i + 1] - v[i]));
            }
        }
        benchmark::DoNotOptimize(pose.local.data());
        t += kStep;
        if (t >= kSeconds) t -= kSeconds;
    }
    report(state, joints);
}
BENCHMARK(BM_SampleNaiveLinear)->Arg(18)->Arg(1000)->ArgName("joints");

void sampleArgs(benchmark::internal::Benchmark* b) {
    for (int joints : {18, 1000})
        for (Interpolation how : {Interpolation::Linear, Interpolation::Spline}) b->Args({joints, static_cast<int>(how)});
    b->ArgNames({"joints", "interp"});
}
BENCHMARK(BM_SampleJob)->Apply(sampleArgs);
BENCHMARK(BM_SamplePlainLoop)->Apply(sampleArgs);

// Model1 (18 joints, 13,336 vertices) playing a dense spline clip, on one thread.
struct Model1Frame {
    CharacterPtr character = loadCharacter(AssetSpec::fromArgument(std::string(MARIONETTE_COURSE_DATA) + "/Model1"));
    ClipPtr clip = denseClip(character->skeleton.size(), Interpolation::Spline);
    ClipSampler sampler{clip, character->skeleton};
    ThreadPool pool{1};
    Pose pose;
    AffineList world, skin;
    std::vector<Vec3> positions = std::vector<Vec3>(character->mesh.vertexCount()), normals = positions;
    float t = 0;

    void sample() {
        sampler.sample(t, pose);
        t += kStep;
        if (t >= kSeconds) t -= kSeconds;
    }
    void kinematics() {
        forwardKinematics(character->skeleton, pose, world);
        skinningTransforms(world, character->inverseBinds, skin);
    }
    void skinMesh() {
        SkinOptions one;
        one.pool = &pool;
        defaultSkinningMethod().skin({*character, skin, {}}, {positions, normals}, one);
    }
};

Model1Frame& model1() {
    static Model1Frame f;
    return f;
}

// part: 0 the whole frame, 1 sampling, 2 forward kinematics, 3 skinning (positions + normals, LBS)
void BM_FrameModel1(benchmark::State& state) {
    Model1Frame& f = model1();
    f.sample(), f.kinematics(), f.skinMesh();  // warm: the packed skin is built once
    const int part = static_cast<int>(state.range(0));
    for (auto _ : state) {
        if (part == 0 || part == 1) f.sample();
        if (part == 0 || part == 2) f.kinematics();
        if (part == 0 || part == 3) f.skinMesh();
        benchmark::DoNotOptimize(f.positions.data());
    }
}
BENCHMARK(BM_FrameModel1)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->ArgName("part")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
