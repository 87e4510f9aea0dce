// Mesh IK's examples from frames of a clip (example_sources.hpp): a .keys clip sampled at its
// key times gives exactly the examples of the same poses read from pose files; times clamp
// (or loop); and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/io/keys/keys_file.hpp"
#include "core/io/pose_file.hpp"
#include "core/meshik/example_sources.hpp"
#include "meshik_scenes.hpp"
#include "test_support.hpp"

using namespace marionette;
using namespace marionette::meshik;
using namespace meshik_scenes;

namespace {

// Three poses of the bar (4 joints), as pose files and as the keys of one clip; the second
// key is linear, the others spline (the default), so the clip bends between them.
const char* const kPoses[] = {
    "0 0 0\n0 0 0\n0 0 0\n0 0 0\n",
    "0 0 0\n0 0.3 0.7\n0 0 0.7\n0 0 0\n",
    "0 0 0\n0 0 -0.6 t 0 1.2 0\n0 0 -0.6\n0 0 0\n",
};
const float kTimes[] = {0.0f, 0.5f, 1.25f};

ClipPtr barClip(const Skeleton& skeleton) {
    std::string text = "# bend\n";
    for (int k = 0; k < 3; ++k)
        text += "key " + std::to_string(kTimes[k]) + (k == 1 ? " linear\n" : "\n") + kPoses[k];
    return std::make_shared<const Clip>(parseKeys(text, "bend.keys", &skeleton));
}

void expectSameMeshes(const std::vector<ExampleMesh>& a, const std::vector<ExampleMesh>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t e = 0; e < a.size(); ++e) {
        ASSERT_EQ(a[e].positions.size(), b[e].positions.size());
        float worst = 0.0f;
        for (std::size_t v = 0; v < a[e].positions.size(); ++v)
            worst = std::max(worst, (a[e].positions[v] - b[e].positions[v]).norm());
        EXPECT_LT(worst, 1e-6f) << "example " << e;
    }
}

}  // namespace

TEST(ClipExamples, KeysFramesAtTheirKeyTimesAreThePoseFilesExamples) {
    const CharacterPtr c = bar(24, 12);
    const ClipPtr clip = barClip(c->skeleton);
    std::vector<Pose> poses;
    for (const char* text : kPoses) poses.push_back(parsePose(text, "key.pose", c->skeleton));
    for (const char* id : {"lbs", "dqs"}) {
        SCOPED_TRACE(id);
        const auto fromFiles = examplesFromPoses(c, poses, {}, method(id));
        const std::vector<float> times = clipKeyFrameTimes(*clip);
        ASSERT_EQ(times, std::vector<float>(std::begin(kTimes), std::end(kTimes)));
        const auto fromClip = examplesFromClip(c, clip, times, false, method(id));
        expectSameMeshes(fromClip, fromFiles);
        // Not trivially so: the poses differ from one another.
        EXPECT_GT((fromClip[2].positions.back() - fromClip[0].positions.back()).norm(), 0.5f);
    }
    const auto named = examplesFromClip(c, clip, std::vector<float>{0.5f}, false, method("lbs"));
    EXPECT_EQ(named[0].name, "bend at 0.5 s");
}

TEST(ClipExamples, ACourseModelsKeysFramesAreThePoseFilesExamples) {
    if (!haveCourseData()) GTEST_SKIP() << courseDataMissing();
    const CharacterPtr c = loadCourseModel(1);
    const Pose stride = model1Pose(*c, 1.0f), half = model1Pose(*c, 0.5f);
    const std::string keys = "key 0\n" + formatPose(half, c->skeleton) + "key 2\n" + formatPose(stride, c->skeleton);
    const auto clip = std::make_shared<const Clip>(parseKeys(keys, "stride.keys", &c->skeleton));
    const auto fromClip = examplesFromClip(c, clip, clipKeyFrameTimes(*clip), false, method("lbs"));
    const auto fromPoses =
        examplesFromPoses(c, std::vector<Pose>{parsePose(formatPose(half, c->skeleton), "half.pose", c->skeleton),
                                               parsePose(formatPose(stride, c->skeleton), "stride.pose", c->skeleton)},
                          {}, method("lbs"));
    expectSameMeshes(fromClip, fromPoses);
}

TEST(ClipExamples, TimesPastTheEndsClampUnlessLooped) {
    const CharacterPtr c = bar(24, 12);
    const ClipPtr clip = barClip(c->skeleton);
    const auto& lbs = method("lbs");
    const auto clamped = examplesFromClip(c, clip, std::vector<float>{-1.0f, 9.0f}, false, lbs);
    const auto ends = examplesFromClip(c, clip, std::vector<float>{0.0f, 1.25f}, false, lbs);
    expectSameMeshes(clamped, ends);
    // Looped, 1.25 + 0.5 plays the clip's 0.5, which is not its end.
    const auto looped = examplesFromClip(c, clip, std::vector<float>{1.75f}, true, lbs);
    const auto half = examplesFromClip(c, clip, std::vector<float>{0.5f}, false, lbs);
    expectSameMeshes(looped, half);
    EXPECT_GT((looped[0].positions.back() - ends[1].positions.back()).norm(), 0.1f);
    // Between keys, a frame is neither neighbour.
    const auto between = examplesFromClip(c, clip, std::vector<float>{0.9f}, false, lbs);
    EXPECT_GT((between[0].positions.back() - ends[1].positions.back()).norm(), 1e-3f);
    EXPECT_GT((between[0].positions.back() - half[0].positions.back()).norm(), 1e-3f);
}

TEST(ClipExamples, EvenlySpacedFramesSpanTheClip) {
    Clip clip;
    clip.duration = 2.0f;
    EXPECT_EQ(evenlySpacedFrameTimes(clip, 5), (std::vector<float>{0.0f, 0.5f, 1.0f, 1.5f, 2.0f}));
    EXPECT_EQ(evenlySpacedFrameTimes(clip, 1), std::vector<float>{0.0f});
    clip.duration = 0.0f;
    EXPECT_EQ(evenlySpacedFrameTimes(clip, 4), std::vector<float>{0.0f});
    EXPECT_THROW(evenlySpacedFrameTimes(clip, 0), std::invalid_argument);
}

TEST(ClipExamples, Errors) {
    const CharacterPtr c = bar(24, 12);
    const ClipPtr clip = barClip(c->skeleton);
    const auto& lbs = method("lbs");
    const auto message = [&](const CharacterPtr& who, const ClipPtr& what, std::vector<float> times) {
        try {
            examplesFromClip(who, what, times, false, lbs);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message(c, clip, {}).find("no frame times"), std::string::npos) << message(c, clip, {});
    EXPECT_NE(message(c, clip, {0.0f, std::nanf("")}).find("not finite"), std::string::npos);
    EXPECT_NE(message(c, nullptr, {0.0f}).find("no clip"), std::string::npos);
    // A clip made for a larger skeleton: its track for joint 6 is not one of the bar's joints.
    auto other = std::make_shared<Clip>(*clip);
    other->name = "other";
    other->tracks.push_back(other->tracks.front());
    other->tracks.back().joint = 6;
    const std::string m = message(c, other, {0.0f});
    EXPECT_NE(m.find("joint 6 is not one of the skeleton's 4 joints"), std::string::npos) << m;
    auto noMesh = std::make_shared<Character>(*c);
    noMesh->mesh = Mesh();
    EXPECT_NE(message(noMesh, clip, {0.0f}).find("no mesh"), std::string::npos);
}
