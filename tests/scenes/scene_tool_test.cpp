// The viewer's Scene tool through the Tool interface, without a window: h and m as
// undoable edits of the scene's settings, alt+drag turning the light as one edit, the move
// gizmo's drag as one edit along its axis, and the document made from a scene file.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/tools/tool.hpp"
#include "app/tools/tool_list.hpp"
#include "app/viewer_keys.hpp"
#include "core/builtin/builtin_characters.hpp"
#include "core/scene/scene_bounds.hpp"

namespace marionette::app {
namespace {

// Two humanoids side by side, the second with a pose file of its own.
Scene twoHumanoids() {
    Scene s;
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    s.instances.emplace_back(c, "left").placement.position = Vec3(-1, 0, 0);
    Instance& right = s.instances.emplace_back(c, "right");
    right.placement.position = Vec3(1, 0, 0);
    right.setJointTransform(3, 0.4f, 0, 0);
    right.source.pose = "right.pose";
    return s;
}

class SceneToolTest : public ::testing::Test {
protected:
    SceneToolTest() : tools_(makeTools()) {
        for (const auto& t : tools_)
            if (std::string(t->name()) == "Scene") tool_ = t.get();
        camera_.target = Vec3(0, 0.9f, 0);
        camera_.distance = 6;
        camera_.pitch = 0.3f;
        panes_.emplace_back(PaneSpec{&doc_.scene(), nullptr, {}}, ScreenRect{0, 0, 800, 600}, 1.0f, 600, camera_);
    }
    ToolContext context() { return ToolContext{doc_, view_, camera_, panes_, probe_, status_, 0}; }
    void press(const char* key) {
        for (const KeyBinding& k : tool_->keys())
            if (std::string(k.keyName) == key) {
                ToolContext ctx = context();
                tool_->onKey(ctx, k.action);
                return;
            }
        FAIL() << "the Scene tool binds no " << key;
    }
    bool send(InputEvent e) {
        ToolContext ctx = context();
        return tool_->onInput(ctx, e);
    }
    void drag(double x0, double y0, double dx, double dy, int mods) {
        EXPECT_TRUE(send({InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, mods, true, x0, y0}));
        for (int step = 1; step <= 4; ++step)
            EXPECT_TRUE(send({InputEvent::Move, 0, 0, false, x0 + dx * step / 4, y0 + dy * step / 4}));
        EXPECT_TRUE(send({InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, mods, false, x0 + dx, y0 + dy}));
    }
    void update() {
        ToolContext ctx = context();
        tool_->update(ctx);
    }

    Document doc_{twoHumanoids(), "two.scene"};
    render::ViewOptions view_;
    render::OrbitCamera camera_;
    std::vector<PaneView> panes_;
    UiProbe probe_;
    StatusLine status_;
    std::vector<std::unique_ptr<Tool>> tools_;
    Tool* tool_ = nullptr;
};

TEST_F(SceneToolTest, IsInTheToolListWithItsKeys) {
    ASSERT_NE(tool_, nullptr);
    std::vector<Tool*> all;
    for (const auto& t : tools_) all.push_back(t.get());
    const std::vector<BoundKey> keys = allKeys(viewerKeys(), all);
    for (int key : {GLFW_KEY_H, GLFW_KEY_M}) {
        const auto bound = findKey(keys, key, 0);
        ASSERT_TRUE(bound);
        EXPECT_EQ(bound->owner, tool_);
    }
}

TEST_F(SceneToolTest, ADocumentOfAScenesInstancesHasNothingToSave) {
    EXPECT_EQ(doc_.instanceCount(), 2);
    EXPECT_FALSE(doc_.modified());
    EXPECT_EQ(doc_.record(1).posePath, "right.pose");
    EXPECT_TRUE(doc_.record(1).savedPose.nearlyEquals(doc_.instance(1).pose()));
    EXPECT_EQ(doc_.instance(0).characterPtr(), doc_.instance(1).characterPtr());
}

TEST_F(SceneToolTest, HAndMTurnShadowsAndReflectionOnAndOffAsEdits) {
    ASSERT_NE(tool_, nullptr);
    EXPECT_TRUE(doc_.scene().settings.shadows);
    EXPECT_FALSE(doc_.scene().settings.reflection);
    press("h");
    press("m");
    update();
    EXPECT_FALSE(doc_.scene().settings.shadows);
    EXPECT_TRUE(doc_.scene().settings.reflection);
    EXPECT_FALSE(view_.showShadows);  // what the panes show follows the document
    EXPECT_TRUE(view_.showReflection);
    EXPECT_EQ(doc_.history().undoLabel(), "Reflection on");
    ASSERT_TRUE(doc_.undo());
    ASSERT_TRUE(doc_.undo());
    update();
    EXPECT_TRUE(doc_.scene().settings.shadows);
    EXPECT_FALSE(doc_.scene().settings.reflection);
    EXPECT_TRUE(view_.showShadows);
    ASSERT_TRUE(doc_.redo());
    EXPECT_FALSE(doc_.scene().settings.shadows);
}

TEST_F(SceneToolTest, AltDragTurnsTheLightAsOneEdit) {
    ASSERT_NE(tool_, nullptr);
    const Vec3 before = doc_.scene().settings.lightDirection;
    const std::size_t edits = doc_.history().undoCount();
    drag(400, 300, 120, -40, GLFW_MOD_ALT);
    update();
    const Vec3 after = doc_.scene().settings.lightDirection;
    EXPECT_GT((after.normalized() - before.normalized()).norm(), 0.3f);
    EXPECT_TRUE(view_.keyLightDirection.isApprox(after));
    EXPECT_LT(after.y(), 0.0f) << "the light still shines down";
    EXPECT_EQ(doc_.history().undoCount(), edits + 1);
    ASSERT_TRUE(doc_.undo());
    EXPECT_EQ(doc_.scene().settings.lightDirection, before);
    // A plain drag is the camera's: the tool leaves it alone (away from the gizmo).
    EXPECT_FALSE(send({InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, 0, true, 20, 20}));
}

TEST_F(SceneToolTest, TheGizmoMovesTheActiveInstanceAlongAnAxisAsOneEdit) {
    ASSERT_NE(tool_, nullptr);
    doc_.selection().setInstance(1);
    const Instance& right = doc_.instance(1);
    const Bounds b = restBounds(right);
    const Vec3 origin(b.center().x(), b.min.y(), b.center().z());
    const PaneView& pane = panes_.front();
    const float length = 70.0f * pane.worldPerScreenUnit(origin);
    // Halfway along the X axis's handle, then 80 window units to the right.
    const auto a = pane.toScreen(origin), tip = pane.toScreen(origin + length * Vec3::UnitX());
    ASSERT_TRUE(a && tip);
    const Vec2 middle = 0.5f * (*a + *tip);
    const Vec3 start = right.placement.position;
    const std::size_t edits = doc_.history().undoCount();
    drag(middle.x(), middle.y(), 80, 0, 0);
    const Vec3 moved = doc_.instance(1).placement.position;
    EXPECT_GT(moved.x(), start.x() + 0.1f);
    EXPECT_FLOAT_EQ(moved.y(), start.y());
    EXPECT_FLOAT_EQ(moved.z(), start.z());
    EXPECT_EQ(doc_.instance(0).placement.position, Vec3(-1, 0, 0)) << "only the active instance moves";
    EXPECT_EQ(doc_.history().undoCount(), edits + 1);
    EXPECT_TRUE(doc_.modified());
    ASSERT_TRUE(doc_.undo());
    EXPECT_EQ(doc_.instance(1).placement.position, start);
}

TEST_F(SceneToolTest, NoGizmoOverASceneOfOneCharacter) {
    ASSERT_NE(tool_, nullptr);
    Document single(makeBuiltinCharacter("humanoid"), "humanoid");
    std::vector<PaneView> panes{PaneView(PaneSpec{&single.scene(), nullptr, {}}, ScreenRect{0, 0, 800, 600}, 1.0f, 600, camera_)};
    ToolContext ctx{single, view_, camera_, panes, probe_, status_, 0};
    const Bounds b = restBounds(single.instance(0));
    const auto feet = panes.front().toScreen(Vec3(b.center().x(), b.min.y(), b.center().z()));
    ASSERT_TRUE(feet);
    // A drag that starts at the feet orbits the camera as ever.
    EXPECT_FALSE(tool_->onInput(ctx, {InputEvent::Button, GLFW_MOUSE_BUTTON_LEFT, 0, true, feet->x() + 2, feet->y()}));
}

}  // namespace
}  // namespace marionette::app
