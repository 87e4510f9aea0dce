// Key edits in the document: a ClipEdit is undone exactly (clip and pose), a drag of keys is
// one edit, auto-key turns a pose edit into the edit plus its keys (one undo for both), the
// playhead is not an edit, a clip's instance is "modified" by its clip and not by playing,
// and keyframe files load (undoably) and save.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/document/clip_commands.hpp"
#include "app/document/document.hpp"
#include "core/anim/clip_edit.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/builtin/builtin_characters.hpp"

namespace marionette::app {
namespace {

class ClipCommandsTest : public ::testing::Test {
protected:
    Document doc{makeBuiltinCharacter("humanoid"), "humanoid"};
    const Skeleton& skeleton() const { return doc.instance(0).character().skeleton; }
    int elbow() const { return skeleton().find("l_elbow"); }

    Pose bent(float angle) const {
        Pose p = doc.instance(0).pose();
        setJointEuler(skeleton(), p, elbow(), Vec3(0, 0, angle));
        return p;
    }
    // Keys l_elbow at `time` with `angle`, as k does after the slider.
    void keyElbow(float time, float angle) {
        const int joints[] = {elbow()};
        const ClipPtr& now = doc.instance(0).animation.clip;
        doc.setTime(time);
        doc.perform(std::make_unique<ClipEdit>("Key", doc, 0,
                                               std::make_shared<const Clip>(setKeys(now ? *now : Clip{}, skeleton(), joints, bent(angle), time))));
        doc.sealHistory();
    }
    float elbowAngle() const { return jointEuler(skeleton(), doc.instance(0).pose(), elbow()).z(); }
};

TEST_F(ClipCommandsTest, KeysPlayAndUndoExactly) {
    keyElbow(0, 0.2f);
    keyElbow(1, 0.8f);
    EXPECT_NEAR(elbowAngle(), 0.8f, 1e-6f);  // a key edit poses the instance at the playhead
    doc.setTime(0);
    EXPECT_NEAR(elbowAngle(), 0.2f, 1e-6f);
    doc.setTime(0.5f);
    const float middle = elbowAngle();
    EXPECT_GT(middle, 0.2f);
    EXPECT_LT(middle, 0.8f);
    const Pose before = doc.instance(0).pose();
    const ClipPtr clipBefore = doc.instance(0).animation.clip;
    keyElbow(0.5f, -1.0f);
    EXPECT_NEAR(elbowAngle(), -1.0f, 1e-6f);
    ASSERT_TRUE(doc.undo());
    EXPECT_EQ(doc.instance(0).animation.clip, clipBefore);  // the very clip
    EXPECT_TRUE(doc.instance(0).pose().nearlyEquals(before, 0));
    ASSERT_TRUE(doc.redo());
    EXPECT_NEAR(elbowAngle(), -1.0f, 1e-6f);
    EXPECT_EQ(keyTimes(*doc.instance(0).animation.clip), (std::vector<float>{0, 0.5f, 1}));
}

TEST_F(ClipCommandsTest, ADragOfKeysIsOneEdit) {
    keyElbow(0, 0.2f);
    keyElbow(1, 0.8f);
    const std::size_t edits = doc.history().undoCount();
    const std::uint64_t gesture = doc.newGesture();
    const int joints[] = {elbow()};
    float from = 1;
    for (float to : {1.1f, 1.2f, 1.3f}) {
        doc.perform(std::make_unique<ClipEdit>("Move key", doc, 0,
                                               std::make_shared<const Clip>(moveKeys(*doc.instance(0).animation.clip, joints, from, to)),
                                               gesture));
        from = to;
    }
    EXPECT_EQ(doc.history().undoCount(), edits + 1);
    EXPECT_EQ(keyTimes(*doc.instance(0).animation.clip), (std::vector<float>{0, 1.3f}));
    doc.undo();
    EXPECT_EQ(keyTimes(*doc.instance(0).animation.clip), (std::vector<float>{0, 1}));
}

TEST_F(ClipCommandsTest, AutoKeyKeysWhatAPoseEditChanges) {
    doc.autoKey = true;
    doc.setTime(0.4f);
    const std::uint64_t gesture = doc.newGesture();
    for (float a : {0.1f, 0.3f, 0.6f})  // a slider drag: three frames of one gesture
        doc.perform(PoseEdit::oneJoint(doc, {0, elbow()}, bent(a)[elbow()], "Rotate l_elbow", gesture));
    doc.sealHistory();
    ASSERT_TRUE(doc.instance(0).animation.clip);
    EXPECT_EQ(keyTimes(*doc.instance(0).animation.clip), std::vector<float>{0.4f});
    EXPECT_EQ(doc.history().undoCount(), 1u);
    EXPECT_EQ(doc.history().undoLabel(), "Rotate l_elbow (auto-key)");
    doc.setTime(2);  // one key: held everywhere
    EXPECT_NEAR(elbowAngle(), 0.6f, 1e-6f);
    doc.undo();  // both the pose and the key
    EXPECT_FALSE(doc.instance(0).animation.clip);
    EXPECT_NEAR(elbowAngle(), 0.0f, 1e-7f);
    // With auto-key off a pose edit keys nothing.
    doc.autoKey = false;
    doc.perform(PoseEdit::oneJoint(doc, {0, elbow()}, bent(0.5f)[elbow()], "Rotate l_elbow"));
    EXPECT_FALSE(doc.instance(0).animation.clip);
}

TEST_F(ClipCommandsTest, PlayingIsNotAnEditAndTheClipIsWhatIsSaved) {
    EXPECT_FALSE(doc.modified());
    keyElbow(0, 0.2f);
    keyElbow(1, 0.8f);
    EXPECT_TRUE(doc.modified());
    const auto dir = std::filesystem::temp_directory_path() / ("clip_commands_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "arm.keys").string();
    ASSERT_FALSE(doc.saveKeys(0, path));
    EXPECT_FALSE(doc.modified());
    const std::size_t edits = doc.history().undoCount();
    for (float t = 0; t < 1; t += 0.1f) doc.setTime(t);  // playing
    EXPECT_FALSE(doc.modified());
    EXPECT_EQ(doc.history().undoCount(), edits);

    // A fresh document loads the file: an edit, undoable, and saved as loaded.
    Document other{makeBuiltinCharacter("humanoid"), "humanoid"};
    ASSERT_FALSE(other.loadKeys(0, path));
    EXPECT_FALSE(other.modified());
    EXPECT_EQ(other.record(0).keysPath, path);
    other.setTime(1);
    EXPECT_NEAR(jointEuler(skeleton(), other.instance(0).pose(), elbow()).z(), 0.8f, 1e-6f);
    other.undo();
    EXPECT_FALSE(other.instance(0).animation.clip);
    EXPECT_TRUE(other.record(0).keysPath.empty());
    EXPECT_TRUE(other.loadKeys(0, (dir / "none.keys").string()));  // an error, nothing changes
    std::filesystem::remove_all(dir);
}

TEST_F(ClipCommandsTest, AModelWithMotionOpensPlayingIt) {
    auto clip = std::make_shared<Clip>();
    clip->duration = 1;
    JointTrack t;
    t.joint = 0;
    t.translation.times = {0, 1};
    t.translation.values = {Vec3(0, 1, 0), Vec3(1, 1, 0)};
    clip->tracks.push_back(t);
    Document playing{makeBuiltinCharacter("humanoid"), "humanoid", clip};
    EXPECT_EQ(playing.instance(0).animation.clip, clip);
    EXPECT_FALSE(playing.modified());
    playing.setTime(0.5f);
    EXPECT_NEAR(playing.instance(0).pose()[0].translation.x(), 0.5f, 1e-6f);
    EXPECT_FALSE(playing.modified());
}

}  // namespace
}  // namespace marionette::app
