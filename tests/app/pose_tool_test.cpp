// The Pose tool through the Tool interface, without a window: mouse and key events on a pane
// of the humanoid, as the viewer routes them. Clicks select what is under the cursor; the
// rotate gizmo's rings, trackball, axis keys and typed angles turn the selected joint within
// its limits; the root moves by its handles; IK drags move a joint and its chain, shift+drag
// only the joint, pins hold; each drag is one undoable edit and Esc cancels one.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <cmath>

#include "app/document/pose_commands.hpp"
#include "app/tools/rotate_gizmo.hpp"
#include "app/tools/tool.hpp"
#include "core/anim/clip.hpp"
#include "core/builtin/builtin_characters.hpp"

namespace marionette::app {

std::unique_ptr<Tool> makePoseTool();

namespace {

constexpr float kDegree = 3.14159265f / 180.0f;

class PoseToolTest : public ::testing::Test {
protected:
    PoseToolTest() : tool_(makePoseTool()) {
        camera_.target = Vec3(0, 1.2f, 0);
        camera_.distance = 3.0f;
        panes_.emplace_back(PaneSpec{&doc_.scene(), nullptr, {}}, ScreenRect{0, 0, 1000, 800}, 1.0f, 800, camera_);
    }
    ToolContext context() { return ToolContext{doc_, view_, camera_, panes_, probe_, status_, 0}; }
    const PaneView& pane() const { return panes_.front(); }
    const Skeleton& skeleton() const { return doc_.instance(0).character().skeleton; }
    int joint(const char* name) const { return skeleton().find(name); }
    Vec3 world(const char* name) const { return doc_.instance(0).jointWorld()[joint(name)].translation(); }
    Vec2 screen(const Vec3& p) const { return *pane().toScreen(p); }
    Vec2 screen(const char* name) const { return screen(world(name)); }

    bool send(InputEvent e) {
        ToolContext ctx = context();
        return tool_->onInput(ctx, e);
    }
    bool move(const Vec2& p) { return send({InputEvent::Move, 0, 0, false, p.x(), p.y()}); }
    bool pressAt(const Vec2& p, int mods = 0) {
        move(p);
        return send({InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, mods, true, p.x(), p.y()});
    }
    void release(const Vec2& p) { send({InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, 0, false, p.x(), p.y()}); }
    void key(int code, int mods = 0) { send({InputEvent::Key, code, mods, true, 0, 0}); }
    // A drag as a hand makes it: press, several moves, release.
    void drag(const Vec2& from, const Vec2& to, int mods = 0, bool letGo = true) {
        ASSERT_TRUE(pressAt(from, mods)) << "the press went to the camera";
        for (int k = 1; k <= 8; ++k) move(from + (to - from) * (float(k) / 8.0f));
        if (letGo) release(to);
    }
    void toolKey(const char* name) {
        for (const KeyBinding& k : tool_->keys())
            if (std::string(k.keyName) == name) {
                ToolContext ctx = context();
                tool_->onKey(ctx, k.action);
                return;
            }
        FAIL() << "the Pose tool binds no " << name;
    }
    Vec3 angles(const char* name) const {
        return jointEuler(skeleton(), doc_.instance(0).pose(), joint(name)) / kDegree;
    }
    void select(const char* name) { doc_.selection().set({{0, joint(name)}}); }
    void showSkeleton() {
        view_.showSkeleton = true;
        view_.showMesh = false;
    }

    Document doc_{makeBuiltinCharacter("humanoid"), "humanoid"};
    render::ViewOptions view_;
    render::OrbitCamera camera_;
    std::vector<PaneView> panes_;
    UiProbe probe_;
    StatusLine status_;
    std::unique_ptr<Tool> tool_;
};

TEST_F(PoseToolTest, AClickOnTheMeshSelectsTheJointItFollowsMost) {
    // The middle of the left forearm follows the elbow.
    const Vec2 forearm = screen(0.5f * (world("l_elbow") + world("l_wrist")));
    ASSERT_TRUE(pressAt(forearm));
    release(forearm);
    EXPECT_EQ(doc_.selection().joints(), (std::vector<JointRef>{{0, joint("l_elbow")}}));
    // Ctrl adds; the thigh follows the hip.
    const Vec2 thigh = screen(0.5f * (world("l_hip") + world("l_knee")));
    ASSERT_TRUE(pressAt(thigh, GLFW_MOD_CONTROL));
    release(thigh);
    EXPECT_EQ(doc_.selection().joints(), (std::vector<JointRef>{{0, joint("l_elbow")}, {0, joint("l_hip")}}));
    EXPECT_FALSE(doc_.history().canUndo()) << "selecting is not an edit";
    // A press on nothing is the camera's.
    EXPECT_FALSE(pressAt(Vec2(20, 20)));
}

TEST_F(PoseToolTest, ADragOnALimbTurnsItOnlyWhenItsJointIsSelected) {
    // Nothing selected: a drag on the forearm orbits the camera, and changes nothing else.
    const Vec2 forearm = screen(0.5f * (world("l_elbow") + world("l_wrist")));
    const float yaw = camera_.yaw;
    drag(forearm, forearm + Vec2(80, 10));
    EXPECT_NE(camera_.yaw, yaw) << "the camera did not orbit";
    EXPECT_TRUE(isRestPose(skeleton(), doc_.instance(0).pose()));
    EXPECT_FALSE(doc_.history().canUndo());
    EXPECT_TRUE(doc_.selection().joints().empty());
    // The elbow selected: the same drag turns it.
    camera_.yaw = yaw;
    select("l_elbow");
    drag(forearm, forearm + Vec2(80, 10));
    EXPECT_EQ(camera_.yaw, yaw);
    EXPECT_FALSE(isRestPose(skeleton(), doc_.instance(0).pose()));
    EXPECT_EQ(doc_.history().undoLabel(), "Rotate l_elbow");
}

TEST_F(PoseToolTest, InTheSkeletonViewSpheresAndBonesArePicked) {
    showSkeleton();
    const Vec2 knee = screen("l_knee");
    ASSERT_TRUE(pressAt(knee));
    release(knee);
    EXPECT_EQ(doc_.selection().joints().back().joint, joint("l_knee"));
    // The middle of the shin: its bone turns with the knee too; the upper arm's with the shoulder.
    const Vec2 arm = screen(0.5f * (world("l_shoulder") + world("l_elbow")));
    ASSERT_TRUE(pressAt(arm));
    release(arm);
    EXPECT_EQ(doc_.selection().joints().back().joint, joint("l_shoulder"));
}

TEST_F(PoseToolTest, DraggingARingTurnsAboutItsAxisAsFarAsTheCursorSweeps) {
    select("l_shoulder");
    const RotateGizmo g = RotateGizmo::at(pane(), doc_.instance(0).jointWorld()[joint("l_shoulder")], GizmoFrame::Local);
    // The z ring faces the camera (which looks along -z): grab it up on its right, sweep a
    // quarter turn counterclockwise, up over the top. A turn about +z raises the left arm.
    const Vec2 center = screen(g.center);
    const float r = RotateGizmo::kScreenRadius;
    auto onRing = [&](float degrees) -> Vec2 { return center + r * Vec2(std::cos(degrees * kDegree), -std::sin(degrees * kDegree)); };
    ASSERT_EQ(g.grip(pane(), onRing(45).x(), onRing(45).y()), GizmoGrip::Z);
    ASSERT_TRUE(pressAt(onRing(45)));
    for (int k = 1; k <= 16; ++k) move(onRing(45.0f + 90.0f * float(k) / 16.0f));
    EXPECT_NEAR(angles("l_shoulder").z(), 90.0f, 0.5f);
    EXPECT_NEAR(angles("l_shoulder").x(), 0.0f, 0.5f);
    release(onRing(135));
    EXPECT_GT(world("l_elbow").y(), world("l_shoulder").y() + 0.2f) << "the arm points up";
    ASSERT_EQ(doc_.history().undoCount(), 1u) << "one drag, one edit";
    EXPECT_EQ(doc_.history().undoLabel(), "Rotate l_shoulder");
    doc_.undo();
    EXPECT_TRUE(isRestPose(skeleton(), doc_.instance(0).pose()));
}

TEST_F(PoseToolTest, ATypedNumberSetsTheAngleAndAnAxisKeyConstrainsATrackballDrag) {
    select("l_elbow");
    const Vec2 center = screen("l_elbow");
    // Inside the rings: the trackball. Then y, then -45 typed: the elbow bends 45 degrees.
    const Vec2 inside = center + Vec2(20, 25);
    ASSERT_TRUE(pressAt(inside));
    move(inside + Vec2(10, 5));
    key(GLFW_KEY_Y);
    key(GLFW_KEY_MINUS);
    key(GLFW_KEY_4);
    key(GLFW_KEY_5);
    EXPECT_NEAR(angles("l_elbow").y(), -45.0f, 1e-3f);
    EXPECT_NEAR(angles("l_elbow").x(), 0.0f, 1e-3f);
    key(GLFW_KEY_BACKSPACE);
    EXPECT_NEAR(angles("l_elbow").y(), -4.0f, 1e-3f);
    key(GLFW_KEY_0);
    key(GLFW_KEY_ENTER);
    EXPECT_NEAR(angles("l_elbow").y(), -40.0f, 1e-3f);
    release(inside);
    EXPECT_EQ(doc_.history().undoCount(), 1u);
}

TEST_F(PoseToolTest, TheGizmoRespectsTheJointLimits) {
    // The elbow bends forward only: 45 degrees the other way stays straight.
    select("l_elbow");
    const Vec2 center = screen("l_elbow");
    ASSERT_TRUE(pressAt(center + Vec2(15, 15)));
    move(center + Vec2(20, 20));
    key(GLFW_KEY_Y);
    key(GLFW_KEY_4);
    key(GLFW_KEY_5);
    EXPECT_NEAR(angles("l_elbow").y(), 0.0f, 1e-3f);
    release(center + Vec2(20, 20));
}

TEST_F(PoseToolTest, EscapeCancelsADragAndLeavesNoEdit) {
    select("l_shoulder");
    const Vec2 center = screen("l_shoulder");
    ASSERT_TRUE(pressAt(center + Vec2(10, 10)));
    move(center + Vec2(60, 40));
    EXPECT_FALSE(isRestPose(skeleton(), doc_.instance(0).pose()));
    key(GLFW_KEY_ESCAPE);
    release(center + Vec2(60, 40));
    EXPECT_TRUE(isRestPose(skeleton(), doc_.instance(0).pose()));
    EXPECT_FALSE(doc_.history().canUndo());
}

TEST_F(PoseToolTest, TheRootMovesByItsHandles) {
    select("pelvis");
    const RotateGizmo g = RotateGizmo::at(pane(), doc_.instance(0).jointWorld()[joint("pelvis")], GizmoFrame::Local);
    // The x arrow's end: a drag to the right moves the hips along x only.
    const Vec2 tip = screen(g.center + 1.35f * g.radius * Vec3::UnitX());
    drag(tip, tip + Vec2(50, 30));
    const Vec3 moved = doc_.instance(0).pose()[joint("pelvis")].translation - skeleton().joint(joint("pelvis")).rest.translation;
    EXPECT_GT(moved.x(), 0.05f);
    EXPECT_NEAR(moved.y(), 0.0f, 1e-5f);
    EXPECT_NEAR(moved.z(), 0.0f, 1e-5f);
    EXPECT_EQ(doc_.history().undoLabel(), "Move pelvis");
    // The center dot: in the plane facing the camera.
    const Vec2 center = screen(g.center + moved);
    drag(center, center + Vec2(0, 40));
    EXPECT_LT(doc_.instance(0).pose()[joint("pelvis")].translation.y(), skeleton().joint(joint("pelvis")).rest.translation.y() - 0.05f);
}

TEST_F(PoseToolTest, AnIkDragMovesTheJointAndItsChainAsOneEdit) {
    showSkeleton();
    toolKey("i");
    const Vec3 start = world("l_wrist");
    const Vec2 at = screen("l_wrist");
    drag(at, at + Vec2(-80, 90));
    // The wrist went where the cursor took it (in the plane facing the camera, within reach).
    const Vec3 moved = world("l_wrist");
    EXPECT_GT((moved - start).norm(), 0.1f);
    const Vec2 now = screen(moved);
    EXPECT_LT((now - (at + Vec2(-80, 90))).norm(), 2.0f);
    EXPECT_NE(angles("l_elbow"), Vec3::Zero());
    ASSERT_EQ(doc_.history().undoCount(), 1u);
    EXPECT_EQ(doc_.history().undoLabel(), "IK drag l_wrist");
    // The elbow bent within its limits: forward only.
    EXPECT_LE(angles("l_elbow").y(), 1e-3f);
    doc_.undo();
    EXPECT_TRUE(isRestPose(skeleton(), doc_.instance(0).pose()));
}

TEST_F(PoseToolTest, WithAutoKeyAnIkDragKeysItsChainAndOneUndoTakesBothBack) {
    // The timeline's auto-key: the drag's edit goes through Document::perform, which keys
    // every joint the drag turned at the current time, in the same undoable edit.
    doc_.autoKey = true;
    doc_.setTime(0.5f);
    showSkeleton();
    toolKey("i");
    const Vec2 at = screen("l_wrist");
    drag(at, at + Vec2(-80, 90));
    const Pose posed = doc_.instance(0).pose();
    ASSERT_FALSE(isRestPose(skeleton(), posed));
    ASSERT_EQ(doc_.history().undoCount(), 1u) << "the pose and its keys are one edit";
    EXPECT_EQ(doc_.history().undoLabel(), "IK drag l_wrist (auto-key)");
    ASSERT_TRUE(doc_.instance(0).animation.clip) << "no keys were set";
    const Clip& clip = *doc_.instance(0).animation.clip;
    // Every joint the drag turned (the wrist's chain) has a key at 0.5 holding its new rotation.
    int turned = 0;
    for (int j = 0; j < skeleton().size(); ++j) {
        if (posed[j].rotation.angularDistance(skeleton().joint(j).rest.rotation) < 1e-6f) continue;
        ++turned;
        const JointTrack* track = nullptr;
        for (const JointTrack& t : clip.tracks)
            if (t.joint == j) track = &t;
        ASSERT_TRUE(track) << skeleton().joint(j).name << " turned but has no track";
        ASSERT_EQ(track->rotation.times, std::vector<float>{0.5f}) << skeleton().joint(j).name;
        EXPECT_LT(track->rotation.values[0].angularDistance(posed[j].rotation), 1e-5f) << skeleton().joint(j).name;
    }
    EXPECT_GE(turned, 2) << "the elbow and the shoulder at least";
    for (const char* name : {"l_elbow", "l_shoulder"})
        EXPECT_GT(posed[joint(name)].rotation.angularDistance(skeleton().joint(joint(name)).rest.rotation), 1e-3f) << name;
    // The keys hold the pose: away and back on the timeline, the arm is where the drag left it.
    doc_.setTime(2.0f);
    doc_.setTime(0.5f);
    EXPECT_LT(doc_.instance(0).pose()[joint("l_elbow")].rotation.angularDistance(posed[joint("l_elbow")].rotation), 1e-5f);
    // Ctrl+Z: the pose and the keys go together.
    doc_.undo();
    EXPECT_FALSE(doc_.instance(0).animation.clip) << "the keys are still there";
    EXPECT_TRUE(isRestPose(skeleton(), doc_.instance(0).pose()));
}

TEST_F(PoseToolTest, ShiftDragMovesOnlyThatJoint) {
    showSkeleton();
    toolKey("i");
    const Vec2 at = screen("l_wrist");
    drag(at, at + Vec2(0, 60), GLFW_MOD_SHIFT);
    EXPECT_NE(angles("l_elbow"), Vec3::Zero()) << "its parent turned";
    EXPECT_EQ(angles("l_shoulder"), Vec3::Zero()) << "and nothing above it";
}

TEST_F(PoseToolTest, PinnedFeetStayWhileTheHipsAreDragged) {
    showSkeleton();
    toolKey("i");
    for (const char* foot : {"l_ankle", "r_ankle"}) {
        move(screen(foot));
        toolKey("p");
    }
    const Vec3 left = world("l_ankle"), right = world("r_ankle"), hips = world("pelvis");
    const Vec2 at = screen("pelvis");
    drag(at, at + Vec2(0, 60));
    EXPECT_LT(world("pelvis").y(), hips.y() - 0.05f) << "the hips went down";
    EXPECT_LT((world("l_ankle") - left).norm(), 1e-5f);
    EXPECT_LT((world("r_ankle") - right).norm(), 1e-5f);
    EXPECT_GT(angles("l_knee").x(), 5.0f) << "the knees bent (forward)";
    // A pinned joint is not dragged.
    const std::size_t edits = doc_.history().undoCount();
    drag(screen("l_ankle"), screen("l_ankle") + Vec2(40, 0));
    EXPECT_EQ(doc_.history().undoCount(), edits) << doc_.history().undoLabel();
    // p again unpins.
    move(screen("l_ankle"));
    toolKey("p");
    drag(screen("l_ankle"), screen("l_ankle") + Vec2(30, 0));
    EXPECT_EQ(doc_.history().undoCount(), edits + 1);
}

TEST_F(PoseToolTest, SmallMovesMakeSmallChangesOfPose) {
    // Seen from the front right, the hand circles in front of the body. (Behind it, the arm
    // runs along its limits, where a small move of the hand can take a larger turn of a joint.)
    camera_.yaw = 0.5f;
    panes_.clear();
    panes_.emplace_back(PaneSpec{&doc_.scene(), nullptr, {}}, ScreenRect{0, 0, 1000, 800}, 1.0f, 800, camera_);
    showSkeleton();
    toolKey("i");
    const Vec2 at = screen("l_wrist");
    ASSERT_TRUE(pressAt(at));
    Pose last = doc_.instance(0).pose();
    float worst = 0;
    for (int k = 1; k <= 120; ++k) {
        const float a = 6.2831853f * float(k) / 120.0f;
        move(at + Vec2(-60, 20) + 40.0f * Vec2(std::cos(a), std::sin(a)));
        const Pose& now = doc_.instance(0).pose();
        if (k > 8) worst = std::max(worst, [&] {
            float most = 0;
            for (int j = 0; j < now.size(); ++j) {
                most = std::max(most, now[j].rotation.angularDistance(last[j].rotation));
            }
            return most;
        }());
        last = now;
    }
    release(at);
    // A step of the cursor is about 2 window units here, a few thousandths of the arm.
    EXPECT_LT(worst, 0.1f) << "radians in one step";
}

}  // namespace
}  // namespace marionette::app
