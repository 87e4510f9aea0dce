// Clips out to glTF and back through our reader (gltf_sampler_keys.hpp has the mapping):
// sampled at many times, between keys too, the clip read back agrees with the original
// within 1e-5 wherever the mapping is exact (step, linear, cubic; translation and scale
// splines as CUBICSPLINE), and within kRotationResampleBound (1e-4 rad) for rotation splines,
// which are resampled as LINEAR. Every file is kept for the validator test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/anim/clip_evaluation.hpp"
#include "core/io/gltf/gltf_rotation_resampling.hpp"
#include "core/io/gltf/gltf_sampler_keys.hpp"
#include "core/io/gltf/gltf_writer.hpp"
#include "io_test_support.hpp"

using namespace marionette;

namespace {

template <class T>
Keyframes<T> keys(std::vector<float> times, std::vector<T> values, std::vector<Interpolation> how) {
    Keyframes<T> k;
    k.times = std::move(times);
    k.values = std::move(values);
    k.interpolation = std::move(how);
    return k;
}

Quat euler(float x, float y, float z) {
    return Quat(Eigen::AngleAxisf(z, Vec3::UnitZ()) * Eigen::AngleAxisf(y, Vec3::UnitY()) * Eigen::AngleAxisf(x, Vec3::UnitX()));
}

using I = Interpolation;
const std::vector<float> kTimes = {0.0f, 0.3f, 0.45f, 1.1f, 1.25f, 2.0f};  // non-uniform, as #11's splines are

std::vector<Vec3> points() {
    return {Vec3(0, 0, 0), Vec3(0.4f, 1.2f, -0.3f), Vec3(0.9f, 0.8f, 0.2f), Vec3(-0.5f, 0.1f, 0.7f), Vec3(0.2f, -0.6f, 1.0f),
            Vec3(1.0f, 0.5f, -0.2f)};
}
std::vector<Vec3> scales() {
    return {Vec3(1, 1, 1), Vec3(1.3f, 0.8f, 1), Vec3(0.7f, 1.1f, 1.2f), Vec3(1, 1.4f, 0.9f), Vec3(1.2f, 1, 1), Vec3(1, 1, 1)};
}
std::vector<Quat> turns() {  // up to 2.5 rad between keys about changing axes: far from one axis
    return {euler(0, 0, 0), euler(1.2f, 0.3f, -0.4f), euler(0.2f, 1.5f, 0.6f), euler(-1.0f, 0.4f, 2.0f), euler(0.5f, -0.8f, 0.1f),
            euler(0.1f, 0.2f, 0.3f)};
}
std::vector<Quat> tangentsOf(const std::vector<Quat>& q, float k) {
    std::vector<Quat> t;
    for (const Quat& x : q) t.emplace_back(k * x.w(), k * x.x(), -k * x.y(), 0.5f * k * x.z());
    return t;
}

// A clip that uses every interpolation on every channel, alone and mixed within a track.
Clip everyKind() {
    Clip c;
    c.name = "every kind";
    auto track = [&](int joint) -> JointTrack& {
        c.tracks.emplace_back().joint = joint;
        return c.tracks.back();
    };
    const std::vector<I> spline(6, I::Spline), linear(6, I::Linear), step(6, I::Step), cubic(6, I::Cubic);
    const std::vector<I> mixed = {I::Spline, I::Step, I::Linear, I::Cubic, I::Spline, I::Linear};
    JointTrack& a = track(0);  // splines on all three channels
    a.translation = keys(kTimes, points(), spline);
    a.rotation = keys(kTimes, turns(), spline);
    a.scale = keys(kTimes, scales(), spline);
    JointTrack& b = track(1);  // mixed on all three
    b.translation = keys(kTimes, points(), mixed);
    b.translation.inTangents = b.translation.outTangents = std::vector<Vec3>(6, Vec3(0.5f, -1, 2));
    b.translation.outTangents[3] = Vec3(-3, 1, 0);
    b.rotation = keys(kTimes, turns(), mixed);
    b.rotation.inTangents = tangentsOf(turns(), 0.6f);
    b.rotation.outTangents = tangentsOf(turns(), -0.4f);
    b.scale = keys(kTimes, scales(), {I::Step, I::Linear, I::Step, I::Linear, I::Step, I::Step});
    JointTrack& d = track(2);  // one kind each: exact
    d.translation = keys(kTimes, points(), step);
    d.rotation = keys(kTimes, turns(), linear);
    d.scale = keys(kTimes, scales(), cubic);
    d.scale.inTangents = d.scale.outTangents = std::vector<Vec3>(6, Vec3(0.2f, 0.1f, -0.3f));
    JointTrack& e = track(3);
    e.translation = keys(kTimes, points(), linear);
    e.rotation = keys(kTimes, turns(), cubic);
    e.rotation.inTangents = tangentsOf(turns(), 0.3f);
    e.rotation.outTangents = tangentsOf(turns(), 0.2f);
    e.scale = keys<Vec3>({0.5f}, {Vec3(2, 2, 2)}, {I::Spline});  // one key
    JointTrack& f = track(4);
    f.rotation = keys(kTimes, turns(), step);
    f.translation = keys<Vec3>({0.0f, 2.0f}, {Vec3(0, 1, 0), Vec3(0, 2, 0)}, {I::Spline, I::Spline});
    c.duration = 2.0f;
    return c;
}

// Writes the clip on `character` as a .glb (kept for the validator), reads it back.
Asset throughGltf(const CharacterPtr& character, const Clip& clip, const std::string& name, std::vector<std::string>* notes = nullptr) {
    iotest::ScratchDir dir;
    Asset a;
    a.source = name;
    a.characters.push_back(character);
    a.clips.push_back(std::make_shared<Clip>(clip));
    GltfWriteOptions o;
    o.notes = notes;
    const std::string path = dir / name;
    writeGltf(a, path, o);
    const std::string keep = iotest::exportPath(name);
    if (!keep.empty()) std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
    return loadAsset(AssetSpec::fromArgument(path));
}

CharacterPtr humanoid() { return loadAsset(AssetSpec::fromArgument("humanoid")).characters.at(0); }

// Times to compare at: every key, just before and after each, and many in between.
std::vector<float> sampleTimes() {
    std::vector<float> t;
    for (int k = 0; k <= 4000; ++k) t.push_back(-0.1f + 2.2f * float(k) / 4000);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 2.0f);
    for (int k = 0; k < 4000; ++k) t.push_back(u(rng));
    for (float key : kTimes)
        for (float d : {-1e-3f, -1e-6f, 0.0f, 1e-6f, 1e-3f}) t.push_back(key + d);
    return t;
}

struct Errors {
    double translation = 0, rotation = 0, scale = 0;
};

// The largest differences between the two clips' channels for one joint, over sampleTimes().
Errors compare(const Clip& a, const Clip& b, const Skeleton& s, int joint) {
    Errors e;
    for (float t : sampleTimes()) {
        const Pose pa = evaluateClip(a, s, t), pb = evaluateClip(b, s, t);
        const Transform &x = pa[joint], &y = pb[joint];
        e.translation = std::max(e.translation, double((x.translation - y.translation).norm()));
        e.scale = std::max(e.scale, double((x.scale - y.scale).norm()));
        e.rotation = std::max(e.rotation, gltf::angleBetween(x.rotation, y.rotation));
    }
    return e;
}

}  // namespace

TEST(GltfAnimationExport, EveryInterpolationRoundTripsWithinItsBound) {
    const CharacterPtr c = humanoid();
    ASSERT_GE(c->skeleton.size(), 5);
    const Clip clip = everyKind();
    std::vector<std::string> notes;
    const Asset back = throughGltf(c, clip, "anim-every-kind.glb", &notes);
    ASSERT_EQ(back.clips.size(), 1u);
    EXPECT_EQ(back.clips[0]->name, "every kind");
    EXPECT_FLOAT_EQ(back.clips[0]->duration, 2.0f);
    const double exact = 1e-5, resampled = gltf::kRotationResampleBound;
    for (int joint = 0; joint < 5; ++joint) {
        SCOPED_TRACE("joint " + std::to_string(joint));
        const Errors e = compare(clip, *back.clips[0], c->skeleton, joint);
        EXPECT_LT(e.translation, exact);
        EXPECT_LT(e.scale, exact);
        // Joints 0 and 1 have spline rotations (resampled), the others one exact kind each.
        EXPECT_LT(e.rotation, joint <= 1 ? resampled : exact);
    }
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("2 rotation channels with spline keys written as LINEAR samples"), std::string::npos) << notes[0];
}

// Resampling is not free: a wide, fast rotation spline needs many samples, and they must all
// hold the bound; the first key, the last and the exact ones come through untouched.
TEST(GltfAnimationExport, RotationSplinesAreResampledWithinTheBound) {
    const Keyframes<Quat> k = keys(kTimes, turns(), std::vector<I>(6, I::Spline));
    const gltf::ResampledRotation r = gltf::resampleAsSlerp(k);
    EXPECT_TRUE(r.resampled);
    EXPECT_GT(r.times.size(), 10 * kTimes.size());  // far more than the keys
    EXPECT_LT(r.maxMeasuredError, gltf::kRotationResampleBound);
    EXPECT_EQ(r.times.front(), 0.0f);
    EXPECT_EQ(r.times.back(), 2.0f);
    for (std::size_t i = 1; i < r.times.size(); ++i) {
        EXPECT_GT(r.times[i], r.times[i - 1]);
        EXPECT_GE(r.values[i].dot(r.values[i - 1]), 0.0f);  // one hemisphere: any viewer's slerp takes this path
    }
    // Independently of the resampler's own checks: slerp between its samples, at times it never looked at.
    Keyframes<Quat> linear = keys(r.times, r.values, std::vector<I>(r.times.size(), I::Linear));
    double worst = 0;
    for (float t : sampleTimes()) worst = std::max(worst, gltf::angleBetween(evaluateChannel(k, t), evaluateChannel(linear, t)));
    EXPECT_LT(worst, gltf::kRotationResampleBound);
    EXPECT_GT(worst, 1e-3 * gltf::kRotationResampleBound);  // it is an approximation, and the test can see it
    // A looser bound takes fewer samples.
    EXPECT_LT(gltf::resampleAsSlerp(k, 1e-2).times.size(), r.times.size());
}

// The samplers in the file are the kinds the mapping promises, and spline tangents follow
// glTF's convention (per second; the player multiplies by the segment's duration).
TEST(GltfAnimationExport, SamplersUseTheMappingsInterpolations) {
    const Clip clip = everyKind();
    const JointTrack &a = clip.tracks[0], &b = clip.tracks[1], &d = clip.tracks[2];
    EXPECT_STREQ(gltf::samplerKeys(a.translation).interpolation, "CUBICSPLINE");
    EXPECT_STREQ(gltf::samplerKeys(a.scale).interpolation, "CUBICSPLINE");
    EXPECT_STREQ(gltf::samplerKeys(a.rotation).interpolation, "LINEAR");
    EXPECT_TRUE(gltf::samplerKeys(a.rotation).resampled);
    EXPECT_STREQ(gltf::samplerKeys(b.scale).interpolation, "LINEAR");  // step and linear: hold keys, no resampling
    EXPECT_STREQ(gltf::samplerKeys(d.translation).interpolation, "STEP");
    EXPECT_STREQ(gltf::samplerKeys(d.rotation).interpolation, "LINEAR");
    EXPECT_FALSE(gltf::samplerKeys(d.rotation).resampled);
    EXPECT_STREQ(gltf::samplerKeys(d.scale).interpolation, "CUBICSPLINE");
    EXPECT_STREQ(gltf::samplerKeys(clip.tracks[3].rotation).interpolation, "CUBICSPLINE");

    // Two keys 2 s apart, spline: the one-sided tangents are the chord's slope per second,
    // (2 - 1) / 2 = 0.5 in y, not the 1.0 a per-segment tangent would be.
    const gltf::SamplerKeys s = gltf::samplerKeys(clip.tracks[4].translation);
    ASSERT_EQ(s.values.size(), 2u * 9);
    EXPECT_FLOAT_EQ(s.values[7], 0.5f);       // key 0's out-tangent, y
    EXPECT_FLOAT_EQ(s.values[9 + 1], 0.5f);   // key 1's in-tangent, y
    EXPECT_FLOAT_EQ(s.values[4], 1.0f);       // key 0's value, y

    // A step inside a LINEAR sampler: a hold key one float before the next key.
    const gltf::SamplerKeys held = gltf::samplerKeys(b.scale);
    EXPECT_EQ(held.times.size(), kTimes.size() + 3);
    EXPECT_EQ(held.times[1], std::nextafter(kTimes[1], 0.0f));
}

// Two tracks for one joint: the later one's channels win, as when sampling, and the file
// keeps one channel per node and path (the validator's rule).
TEST(GltfAnimationExport, ALaterTrackForAJointWins) {
    const CharacterPtr c = humanoid();
    Clip clip;
    clip.name = "twice";
    JointTrack first, second;
    first.joint = second.joint = 1;
    first.translation = keys<Vec3>({0.0f, 1.0f}, {Vec3(0, 0, 0), Vec3(1, 0, 0)}, {I::Linear, I::Linear});
    first.rotation = keys<Quat>({0.0f, 1.0f}, {euler(0, 0, 0), euler(0, 0, 1)}, {I::Linear, I::Linear});
    second.translation = keys<Vec3>({0.0f, 1.0f}, {Vec3(0, 0, 0), Vec3(0, 2, 0)}, {I::Spline, I::Spline});
    clip.tracks = {first, second};
    clip.duration = 1;
    const Asset back = throughGltf(c, clip, "anim-twice.glb");
    ASSERT_EQ(back.clips.size(), 1u);
    ASSERT_EQ(back.clips[0]->tracks.size(), 1u);
    const Errors e = compare(clip, *back.clips[0], c->skeleton, 1);
    EXPECT_LT(e.translation, 1e-5);
    EXPECT_LT(e.rotation, 1e-5);
}

TEST(GltfAnimationExport, ClipsGlTFCannotHoldAreRefusedWithTheReason) {
    const CharacterPtr c = humanoid();
    Clip early;
    early.name = "early";
    early.tracks.emplace_back().joint = 0;
    early.tracks[0].translation = keys<Vec3>({-0.5f, 1.0f}, {Vec3(0, 0, 0), Vec3(1, 0, 0)}, {I::Linear, I::Linear});
    Asset a;
    a.characters.push_back(c);
    a.clips.push_back(std::make_shared<Clip>(early));
    try {
        encodeGltf(a, {});
        FAIL() << "a key before 0 s was written";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("clip 'early' has a key before time 0"), std::string::npos) << e.what();
    }
    Clip outside = early;
    outside.name = "outside";
    outside.tracks[0].joint = c->skeleton.size();
    outside.tracks[0].translation.times = {0.0f, 1.0f};
    a.clips = {std::make_shared<Clip>(outside)};
    EXPECT_THROW(encodeGltf(a, {}), std::runtime_error);
}
