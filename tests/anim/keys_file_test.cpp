// .keys files: the issue's example read as it says, pose-line meaning (rest-relative angles,
// rest t and s where a line leaves them out), file:line errors, and writing that reads back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "anim_test_support.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/io/asset_spec.hpp"
#include "core/io/keys/keys_file.hpp"
#include "test_support.hpp"

using namespace marionette;
using namespace marionette::test;

namespace {

const char* kWave =
    "# wave\n"
    "key 0\n"
    "0 0 0\n"
    "key 0.5 linear\n"
    "0 0 0\n"
    "0 0 0.8\n"
    "key 1.25\n"
    "0 0 0\n"
    "0 0 -0.4\n";

float rz(const Pose& p, const Skeleton& s, int joint) { return jointEuler(s, p, joint).z(); }

const JointTrack* trackFor(const Clip& c, int joint) {
    for (const JointTrack& t : c.tracks)
        if (t.joint == joint) return &t;
    return nullptr;
}

}  // namespace

TEST(KeysFile, ReadsTheIssuesExample) {
    const Skeleton s = chainSkeleton(3);
    const Clip clip = parseKeys(kWave, "wave.keys", &s);
    EXPECT_EQ(clip.name, "wave");
    EXPECT_FLOAT_EQ(clip.duration, 1.25f);
    // Joint 0 is keyed at rest everywhere: no track is needed; joint 2 is keyed nowhere.
    EXPECT_EQ(trackFor(clip, 0), nullptr);
    EXPECT_EQ(trackFor(clip, 2), nullptr);
    const JointTrack* j1 = trackFor(clip, 1);
    ASSERT_NE(j1, nullptr);
    EXPECT_EQ(j1->rotation.times, (std::vector<float>{0.5f, 1.25f}));
    EXPECT_EQ(j1->rotation.interpolation[0], Interpolation::Linear);
    EXPECT_EQ(j1->rotation.interpolation[1], Interpolation::Spline);
    EXPECT_TRUE(j1->translation.empty() && j1->scale.empty());
    // Joint 1 holds 0.8 about z until 0.5, then goes linearly to -0.4 at 1.25.
    for (float t : {0.0f, 0.25f, 0.5f}) EXPECT_NEAR(rz(evaluateClip(clip, s, t), s, 1), 0.8f, 1e-6f) << t;
    EXPECT_NEAR(rz(evaluateClip(clip, s, 0.875f), s, 1), 0.2f, 1e-6f);
    EXPECT_NEAR(rz(evaluateClip(clip, s, 1.25f), s, 1), -0.4f, 1e-6f);
    EXPECT_NEAR(rz(evaluateClip(clip, s, 9.0f), s, 1), -0.4f, 1e-6f);
}

TEST(KeysFile, LinesArePoseLinesOnTheRestPose) {
    std::vector<Joint> joints(2);
    joints[0].name = "root";
    joints[0].rest.rotation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitY()));
    joints[0].rest.translation = Vec3(0, 2, 0);
    joints[1].name = "tip";
    joints[1].parent = 0;
    joints[1].rest.translation = Vec3(1, 0, 0);
    joints[1].rest.scale = Vec3(2, 2, 2);
    const Skeleton s = Skeleton::fromJoints(joints);
    const Clip clip = parseKeys("key 0\n0 0 0\n0 0 0 s 1 1 1\nkey 1 step\n0.3 0 0 t 0 5 0\n0 0 0\nkey 2\n0 0 0\n", "k.keys", &s);
    const Pose at0 = evaluateClip(clip, s, 0), at1 = evaluateClip(clip, s, 1), at2 = evaluateClip(clip, s, 2);
    EXPECT_TRUE(at0[0].nearlyEquals(s.joint(0).rest));  // no t: the rest translation at that key
    EXPECT_LT(angleBetween(at1[0].rotation, s.joint(0).rest.rotation * quatFromEulerXYZ(Vec3(0.3f, 0, 0))), 1e-6f);
    EXPECT_EQ(at1[0].translation, Vec3(0, 5, 0));
    EXPECT_EQ(at2[0].translation, Vec3(0, 2, 0));  // back to the rest at key 2
    EXPECT_EQ(at0[1].scale, Vec3(1, 1, 1));
    EXPECT_EQ(at1[1].scale, Vec3(2, 2, 2));  // the line without s is the rest scale
    EXPECT_EQ(evaluateClip(clip, s, 1.5f)[1].scale, Vec3(2, 2, 2));  // its last key holds
}

TEST(KeysFile, ReadWithoutASkeletonKeepsWhatIsWritten) {
    const Clip clip = parseKeys("key 0\n0 0 0 t 0 0 0\n0 0 1\nkey 1\n0 0 0\n", "bare.keys", nullptr);
    const JointTrack* j0 = trackFor(clip, 0);
    ASSERT_NE(j0, nullptr);
    EXPECT_EQ(j0->translation.times, std::vector<float>{0.0f});  // a key only where `t` was written
    EXPECT_TRUE(j0->rotation.empty());
    ASSERT_NE(trackFor(clip, 1), nullptr);
}

TEST(KeysFile, ErrorsNameFileAndLine) {
    const Skeleton s = chainSkeleton(2);
    const auto parse = [&](const char* text) { return [&s, text] { parseKeys(text, "bad.keys", &s); }; };
    expectInputError(parse("key 0\n0 0 0\nkey 0\n"), 3, "key time 0 is not after the previous key's 0");
    expectInputError(parse("key 1\nkey 0.5\n"), 2, "strictly increase");
    expectInputError(parse("key 0 cubic\n"), 1, "'cubic' is not an interpolation: step, linear or spline");
    expectInputError(parse("# c\n0 0 0\n"), 2, "a joint line before the first 'key TIME");
    expectInputError(parse("key 0\n0 0 0\n0 0 0\n0 0 0\n"), 4, "more joint lines at key 0 than the skeleton's 2 joints");
    expectInputError(parse("key\n"), 1, "expected 'key TIME [step|linear|spline]'");
    expectInputError(parse("key 0 linear extra\n"), 1, "expected 'key TIME");
    expectInputError(parse("key zero\n"), 1, "key time 'zero' is not a number");
    expectInputError(parse("key nan\n"), 1, "key time");
    expectInputError(parse("key 0\n0 0 x\n"), 2, "rz 'x' is not a number");
    expectInputError(parse("key 0\n0 0 0 t 1 2\n"), 2, "'t' needs three numbers");
    expectInputError(parse("key 0\n0 0\n"), 2, "expected 'rx ry rz");
    expectInputError(parse("# only comments\n\n"), 0, "no 'key TIME");
}

TEST(KeysFile, CrlfAndCommentsAnywhere) {
    const Skeleton s = chainSkeleton(2);
    const Clip a = parseKeys(kWave, "a.keys", &s);
    const Clip b = parseKeys("key 0 # start\r\n0 0 0\r\n\r\nkey 0.5 linear\r\n0 0 0 # root\r\n0 0 0.8\r\nkey 1.25\r\n0 0 0\r\n0 0 -0.4", "b.keys", &s);
    for (float t = 0; t < 1.5f; t += 0.05f) EXPECT_TRUE(evaluateClip(a, s, t).nearlyEquals(evaluateClip(b, s, t), 0)) << t;
}

TEST(KeysFile, WrittenFilesReadBackAsTheSameClip) {
    const Skeleton s = chainSkeleton(3);
    const Clip clip = parseKeys("key 0\n0.1 0.2 0.3 t 1 2 3\n0 0 0.5\n0 1 0 s 1 2 1\nkey 0.4 step\n1 0 0\n"
                                "key 0.9 linear\n0 0 0 t 0 0 0\n0.5 0 0\nkey 2\n-1 0.5 2\n0 0 0\n0 0 0\n",
                                "c.keys", &s);
    const std::string text = formatKeys(clip, s);
    const Clip back = parseKeys(text, "back.keys", &s);
    for (float t = -0.2f; t < 2.3f; t += 0.01f)
        EXPECT_TRUE(evaluateClip(clip, s, t).nearlyEquals(evaluateClip(back, s, t), 2e-6f)) << t << "\n" << text;
}

TEST(KeysFile, AnyClipIsWrittenWithItsValuesAtEveryKeyTime) {
    // Joints keyed at different times and channels: each key time gets a line for every
    // joint up to the last keyed then, with the clip's value there.
    const Skeleton s = chainSkeleton(3);
    Clip clip;
    clip.name = "any";
    clip.duration = 1;
    clip.tracks.resize(2);
    clip.tracks[0].joint = 2;
    clip.tracks[0].rotation = keyframes<Quat>({0, 0.7f}, {Quat::Identity(), Quat(Eigen::AngleAxisf(1, Vec3::UnitX()))}, Interpolation::Linear);
    clip.tracks[1].joint = 0;
    clip.tracks[1].translation = keyframes<Vec3>({0.2f, 1}, {Vec3(0, 1, 0), Vec3(1, 1, 0)}, Interpolation::Spline);
    const Clip back = parseKeys(formatKeys(clip, s), "any.keys", &s);
    for (float t : {0.0f, 0.2f, 0.7f, 1.0f}) EXPECT_TRUE(evaluateClip(clip, s, t).nearlyEquals(evaluateClip(back, s, t), 1e-6f)) << t;
}

TEST(KeysFile, WritesAtomically) {
    const Skeleton s = chainSkeleton(2);
    const Clip clip = parseKeys(kWave, "wave.keys", &s);
    const auto dir = std::filesystem::temp_directory_path() / ("keys_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "out.keys").string();
    writeKeys(path, clip, s);
    const Clip back = readKeys(path, &s);
    EXPECT_EQ(back.name, "out");
    EXPECT_TRUE(evaluateClip(back, s, 0.3f).nearlyEquals(evaluateClip(clip, s, 0.3f), 1e-6f));
    EXPECT_THROW(writeKeys((dir / "no" / "x.keys").string(), clip, s), std::runtime_error);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // nothing half-written beside it
    std::filesystem::remove_all(dir);
}

TEST(KeysFile, LoadsThroughTheRegistryAsClipsOnly) {
    SKIP_WITHOUT_COURSE_DATA();
    const auto dir = std::filesystem::temp_directory_path() / ("keys_asset_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "wave.keys").string();
    std::ofstream(path) << kWave;
    const Asset bare = loadAsset(AssetSpec::fromArgument(path));
    EXPECT_EQ(bare.format, "keys");
    EXPECT_TRUE(bare.characters.empty());
    ASSERT_EQ(bare.clips.size(), 1u);
    EXPECT_EQ(bare.clips[0]->name, "wave");
    AssetSpec spec = AssetSpec::fromArgument(path);
    spec.clipsFor = loadCourseModel(1);
    const Asset bound = loadAsset(spec);
    EXPECT_TRUE(bound.characters.empty());
    EXPECT_NEAR(rz(evaluateClip(*bound.clips[0], spec.clipsFor->skeleton, 0.2f), spec.clipsFor->skeleton, 1), 0.8f, 1e-6f);
    std::filesystem::remove_all(dir);
}
