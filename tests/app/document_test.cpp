// The document: its scene, its commands and its undo history, and what "modified" means.
// Every command is checked to revert exactly (bit for bit) and to redo exactly.
#include "app/document/document.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/document/pose_commands.hpp"
#include "app/document/scene_commands.hpp"
#include "core/builtin/builtin_characters.hpp"
#include "core/io/pose_file.hpp"

namespace marionette::app {
namespace {

namespace fs = std::filesystem;

bool samePose(const Pose& a, const Pose& b) {
    if (a.size() != b.size()) return false;
    for (int j = 0; j < a.size(); ++j)
        if (!sameTransform(a[j], b[j])) return false;
    return true;
}

// Everything a command may change, to compare exactly.
struct Snapshot {
    std::vector<Pose> poses, saved;
    std::vector<std::string> paths;
    std::vector<InstanceLayout> layouts;
    Selection selection;
    std::string source;
    bool modified;

    explicit Snapshot(const Document& d) : selection(d.selection()), source(d.sourceLabel()), modified(d.modified()) {
        for (int i = 0; i < d.instanceCount(); ++i) {
            poses.push_back(d.instance(i).pose());
            saved.push_back(d.record(i).savedPose);
            paths.push_back(d.record(i).posePath);
            layouts.push_back(layoutOf(d.instance(i)));
        }
    }
    bool operator==(const Snapshot& o) const {
        if (poses.size() != o.poses.size()) return false;
        for (std::size_t i = 0; i < poses.size(); ++i)
            if (!samePose(poses[i], o.poses[i]) || !samePose(saved[i], o.saved[i])) return false;
        return paths == o.paths && layouts == o.layouts && selection == o.selection && source == o.source &&
               modified == o.modified;
    }
};

// Performs `command`, then checks that undo gives back exactly the state before it and
// redo exactly the state after it.
void expectRevertsExactly(Document& doc, std::unique_ptr<Command> command) {
    const std::string label = command->label();
    const Snapshot before(doc);
    doc.perform(std::move(command));
    const Snapshot after(doc);
    EXPECT_FALSE(after == before) << label << " changed nothing";
    ASSERT_TRUE(doc.undo()) << label;
    EXPECT_TRUE(Snapshot(doc) == before) << "undoing " << label << " did not restore the state before it";
    ASSERT_TRUE(doc.redo()) << label;
    EXPECT_TRUE(Snapshot(doc) == after) << "redoing " << label << " did not restore the state after it";
}

class DocumentTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("document_test_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }
    static Document humanoid() { return Document(makeBuiltinCharacter("humanoid"), "built-in humanoid"); }
    static int joint(const Document& doc, const char* name) { return doc.instance(0).character().skeleton.find(name); }

    // What a slider does: joint j of instance 0 to these angles, within `gesture`.
    static void slide(Document& doc, int j, const Vec3& euler, std::uint64_t gesture) {
        Pose p = doc.instance(0).pose();
        setJointEuler(doc.instance(0).character().skeleton, p, j, euler);
        doc.perform(PoseEdit::oneJoint(doc, {0, j}, p[j], "Rotate", gesture));
    }
    // A drag from press to release: many frames, one gesture.
    static void drag(Document& doc, int j, const Vec3& to, int frames = 30) {
        doc.sealHistory();
        const std::uint64_t g = doc.newGesture();
        const Vec3 from = jointEuler(doc.instance(0).character().skeleton, doc.instance(0).pose(), j);
        for (int f = 1; f <= frames; ++f) slide(doc, j, from + (to - from) * float(f) / float(frames), g);
        doc.sealHistory();
    }

    fs::path dir_;
};

TEST_F(DocumentTest, StartsWithOneInstanceInItsRestPoseAndNothingToSave) {
    const Document doc = humanoid();
    ASSERT_EQ(doc.instanceCount(), 1);
    EXPECT_TRUE(isRestPose(doc.instance(0).character().skeleton, doc.instance(0).pose()));
    EXPECT_FALSE(doc.modified());
    EXPECT_FALSE(doc.history().canUndo());
    EXPECT_EQ(doc.activeInstance(), 0);
    EXPECT_EQ(doc.sourceLabel(), "built-in humanoid");
}

TEST_F(DocumentTest, EveryCommandRevertsExactly) {
    Document doc = humanoid();
    const Skeleton& s = doc.instance(0).character().skeleton;
    // A pose edit of several joints and every channel, with values that are not round.
    Pose posed = doc.instance(0).pose();
    for (int j = 0; j < s.size(); j += 3) {
        setJointEuler(s, posed, j, Vec3(0.1f * j, -0.37f, 1.0f / 3.0f));
        posed[j].translation += Vec3(0.01f, 0.0f, -0.02f);
        posed[j].scale = Vec3(1.1f, 0.9f, 1.0f);
    }
    expectRevertsExactly(doc, PoseEdit::toPose(doc, 0, posed, "Pose"));
    expectRevertsExactly(doc, PoseEdit::toPose(doc, 0, Pose::rest(s), "Reset pose"));
    const std::string file = write("p.pose", "0.5 0 0\n0 0.25 0 t 0 1.5 0\n");
    expectRevertsExactly(doc, std::make_unique<LoadPoseCommand>(doc, 0, readPose(file, s), file));
    expectRevertsExactly(doc, std::make_unique<InsertInstanceCommand>(1, Instance(makeBuiltinCharacter("lamp"))));
    doc.selection().set({{1, 2}, {0, 3}});
    expectRevertsExactly(doc, std::make_unique<RemoveInstanceCommand>(0));
    InstanceProperties moved = InstanceProperties::of(doc.instance(0));
    moved.name = "lamp 2";
    moved.placement.position = Vec3(1.5f, 0, -0.25f);
    moved.placement.rotationDegrees = Vec3(0, 33.3f, 0);
    moved.method = findSkinningMethod("dqs");
    moved.visible = false;
    expectRevertsExactly(doc, std::make_unique<EditInstanceCommand>("Move lamp", doc, 0, moved));
    expectRevertsExactly(doc, std::make_unique<ReplaceSceneCommand>(
                                  "Open humanoid", Document::freshState({makeBuiltinCharacter("humanoid")}, "humanoid")));
}

TEST_F(DocumentTest, ASliderDragIsOneEditHoweverManyFramesItTakes) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    drag(doc, elbow, Vec3(0, 0, 1.2f), 40);
    EXPECT_EQ(doc.history().undoCount(), 1u);
    EXPECT_EQ(doc.history().undoLabel(), "Rotate");
    EXPECT_TRUE(doc.undo());
    EXPECT_TRUE(isRestPose(doc.instance(0).character().skeleton, doc.instance(0).pose()));
    EXPECT_FALSE(doc.history().canUndo());
}

TEST_F(DocumentTest, TwoDragsUndoAndRedoAsTwoEdits) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow"), knee = joint(doc, "r_knee");
    const Pose rest = doc.instance(0).pose();
    drag(doc, elbow, Vec3(0, 0, 1.2f));
    const Pose one = doc.instance(0).pose();
    drag(doc, knee, Vec3(-0.7f, 0, 0));
    const Pose two = doc.instance(0).pose();
    ASSERT_EQ(doc.history().undoCount(), 2u);
    doc.undo();
    EXPECT_TRUE(samePose(doc.instance(0).pose(), one));
    doc.undo();
    EXPECT_TRUE(samePose(doc.instance(0).pose(), rest));
    doc.redo();
    EXPECT_TRUE(samePose(doc.instance(0).pose(), one));
    doc.redo();
    EXPECT_TRUE(samePose(doc.instance(0).pose(), two));
    EXPECT_FALSE(doc.redo());
}

TEST_F(DocumentTest, TwoDragsOfTheSameSliderAreTwoEdits) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    drag(doc, elbow, Vec3(0, 0, 0.5f));
    drag(doc, elbow, Vec3(0, 0, 1.0f));
    EXPECT_EQ(doc.history().undoCount(), 2u);
}

TEST_F(DocumentTest, ADragThatComesBackToItsStartLeavesNoEdit) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    doc.sealHistory();
    const std::uint64_t g = doc.newGesture();
    slide(doc, elbow, Vec3(0, 0, 0.4f), g);
    slide(doc, elbow, Vec3(0, 0, 0), g);
    EXPECT_FALSE(doc.history().canUndo());
}

TEST_F(DocumentTest, APoseEditHoldsOnlyTheJointsItChanges) {
    // A 20,000-joint chain: moving one joint must not copy the pose into the history.
    std::vector<Joint> joints(20000);
    for (int j = 0; j < int(joints.size()); ++j) {
        joints[j].name = "j" + std::to_string(j);
        joints[j].parent = j - 1;
        joints[j].rest.translation = Vec3(0, j ? 0.01f : 0.0f, 0);
    }
    auto chain = std::make_shared<Character>();
    chain->name = "chain";
    chain->skeleton = Skeleton::fromJoints(std::move(joints));
    chain->inverseBinds = inverseBindsFromRest(chain->skeleton);
    Document doc(chain, "chain");
    drag(doc, 12345, Vec3(0.3f, 0, 0));
    EXPECT_LT(doc.history().bytes(), 1000u);
}

TEST_F(DocumentTest, ModifiedMeansThePoseDiffersFromTheSavedOne) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    drag(doc, elbow, Vec3(0, 0, 0.8f));
    EXPECT_TRUE(doc.modified());
    EXPECT_TRUE(doc.poseModified(0));
    // The slider back at zero: the pose is the saved (rest) one again.
    drag(doc, elbow, Vec3::Zero());
    EXPECT_FALSE(doc.modified());
    drag(doc, elbow, Vec3(0, 0, 0.8f));
    doc.perform(PoseEdit::toPose(doc, 0, Pose::rest(doc.instance(0).character().skeleton), "Reset pose"));
    EXPECT_FALSE(doc.modified()) << "after a reset the pose equals the saved one";
    doc.undo();
    EXPECT_TRUE(doc.modified());
}

TEST_F(DocumentTest, SavingMakesThePoseTheSavedOne) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    drag(doc, elbow, Vec3(0, 0, 0.8f));
    const std::string path = (dir_ / "p.pose").string();
    ASSERT_EQ(doc.savePose(0, path), std::nullopt);
    EXPECT_FALSE(doc.modified());
    EXPECT_EQ(doc.record(0).posePath, path);
    EXPECT_EQ(doc.history().undoCount(), 1u) << "saving is not an edit";
    doc.perform(PoseEdit::toPose(doc, 0, Pose::rest(doc.instance(0).character().skeleton), "Reset pose"));
    EXPECT_TRUE(doc.modified()) << "the rest pose is not what was saved";
    doc.undo();
    EXPECT_FALSE(doc.modified()) << "undo brought back the saved pose";
}

TEST_F(DocumentTest, LoadingAPoseIsAnEditThatAlsoSetsTheSavedPose) {
    Document doc = humanoid();
    const int elbow = joint(doc, "l_elbow");
    drag(doc, elbow, Vec3(0, 0, 0.8f));
    const Pose dragged = doc.instance(0).pose();
    const std::string path = write("p.pose", "0 0 0\n0.25 -0.5 0.75\n");
    ASSERT_EQ(doc.loadPose(0, path), std::nullopt);
    EXPECT_FALSE(doc.modified());
    EXPECT_EQ(doc.record(0).posePath, path);
    EXPECT_TRUE(jointEuler(doc.instance(0).character().skeleton, doc.instance(0).pose(), 1)
                    .isApprox(Vec3(0.25f, -0.5f, 0.75f), 1e-6f));
    EXPECT_EQ(doc.history().undoLabel(), "Load pose p.pose");
    doc.undo();
    EXPECT_TRUE(samePose(doc.instance(0).pose(), dragged));
    EXPECT_TRUE(doc.modified()) << "the dragged pose was never saved";
    EXPECT_EQ(doc.record(0).posePath, "");
}

TEST_F(DocumentTest, ABadPoseFileChangesNothing) {
    Document doc = humanoid();
    drag(doc, 3, Vec3(0.25f, 0, 0));
    const Snapshot before(doc);
    const auto error = doc.loadPose(0, write("bad.pose", "0 0 0\n0 zero 0\n"));
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(error->find("bad.pose:2:"), std::string::npos) << *error;
    EXPECT_TRUE(Snapshot(doc) == before);
    EXPECT_EQ(doc.history().undoCount(), 1u);
}

TEST_F(DocumentTest, SavingWhereNothingCanBeWrittenKeepsThePoseUnsaved) {
    Document doc = humanoid();
    drag(doc, 3, Vec3(0.25f, 0, 0));
    EXPECT_TRUE(doc.savePose(0, (dir_ / "no such dir" / "p.pose").string()).has_value());
    EXPECT_TRUE(doc.modified());
    EXPECT_EQ(doc.record(0).posePath, "");
}

TEST_F(DocumentTest, ABadModelChangesNothing) {
    Document doc = humanoid();
    drag(doc, 4, Vec3(0, 0.5f, 0));
    const Snapshot before(doc);
    write("broken.skel", "0 0 0 -1\n0 1 0 7\n");
    write("broken.obj", "v 0 0 0\n");
    write("broken.attach", "1\n");
    const auto error = doc.openModel(AssetSpec::fromArgument((dir_ / "broken").string()));
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(error->find("broken.skel:2:"), std::string::npos) << *error;
    EXPECT_TRUE(doc.openModel(AssetSpec::fromArgument((dir_ / "missing").string())).has_value());
    EXPECT_TRUE(Snapshot(doc) == before);
    EXPECT_EQ(doc.history().undoCount(), 1u);
}

TEST_F(DocumentTest, OpeningAModelIsUndoable) {
    Document doc = humanoid();
    drag(doc, 4, Vec3(0, 0.5f, 0));
    doc.selection().click({0, 4}, {}, std::vector<int>{4});
    const Snapshot before(doc);
    const std::uint64_t revision = doc.sceneRevision();
    write("two.skel", "0 0 0 -1\n0 1 0 0\n");
    write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write("two.attach", "0\n0\n1\n");
    ASSERT_EQ(doc.openModel(AssetSpec::fromArgument((dir_ / "two").string())), std::nullopt);
    EXPECT_NE(doc.sceneRevision(), revision);
    ASSERT_EQ(doc.instanceCount(), 1);
    EXPECT_EQ(doc.instance(0).character().skeleton.size(), 2);
    EXPECT_FALSE(doc.modified());
    EXPECT_TRUE(doc.selection().empty());
    EXPECT_EQ(doc.history().undoLabel(), "Open two");
    doc.undo();
    EXPECT_TRUE(Snapshot(doc) == before) << "undo brings back the character, its pose and the selection";
    EXPECT_TRUE(doc.modified());
    doc.redo();
    EXPECT_EQ(doc.instance(0).character().skeleton.size(), 2);
}

TEST_F(DocumentTest, SceneEditsCountAsUnsavedUntilUndone) {
    Document doc = humanoid();
    doc.perform(std::make_unique<InsertInstanceCommand>(1, Instance(makeBuiltinCharacter("lamp"))));
    EXPECT_TRUE(doc.modified());
    EXPECT_FALSE(doc.poseModified(1));
    doc.undo();
    EXPECT_FALSE(doc.modified());
    InstanceProperties hidden = InstanceProperties::of(doc.instance(0));
    hidden.visible = false;
    doc.perform(std::make_unique<EditInstanceCommand>("Hide", doc, 0, hidden));
    EXPECT_TRUE(doc.modified());
    doc.markSaved();
    EXPECT_FALSE(doc.modified());
}

TEST_F(DocumentTest, AnInstanceDragIsOneEdit) {
    Document doc = humanoid();
    const std::uint64_t g = doc.newGesture();
    for (int f = 1; f <= 10; ++f) {
        InstanceProperties p = InstanceProperties::of(doc.instance(0));
        p.placement.position.x() = 0.1f * f;
        doc.perform(std::make_unique<EditInstanceCommand>("Move humanoid", doc, 0, p, g));
    }
    EXPECT_EQ(doc.history().undoCount(), 1u);
    doc.undo();
    EXPECT_EQ(doc.instance(0).placement.position, Vec3::Zero());
}

TEST_F(DocumentTest, RemovingAnInstanceFixesTheSelectionAndUndoRestoresIt) {
    Document doc = humanoid();
    doc.perform(std::make_unique<InsertInstanceCommand>(1, Instance(makeBuiltinCharacter("lamp"))));
    doc.selection().set({{0, 2}, {1, 1}});
    const Selection before = doc.selection();
    doc.perform(std::make_unique<RemoveInstanceCommand>(0));
    EXPECT_EQ(doc.instance(0).character().name, "lamp");
    EXPECT_EQ(doc.selection().joints(), (std::vector<JointRef>{{0, 1}}));
    doc.undo();
    EXPECT_EQ(doc.instance(0).character().name, "humanoid");
    EXPECT_TRUE(doc.selection() == before);
}

}  // namespace
}  // namespace marionette::app
