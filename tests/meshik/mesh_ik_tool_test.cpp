// The viewer's mesh IK tool through the Tool interface, without a window: a click makes a
// handle, a box makes one handle of many vertices, a drag moves the mesh and is one undoable
// edit, and undo gives the mesh back to the tool. The window test (tests/app/
// meshik_window_test.sh) drives the same tool with real input.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/tools/tool_list.hpp"
#include "meshik_scenes.hpp"

namespace marionette::app {
namespace {

class MeshIkToolTest : public ::testing::Test {
protected:
    MeshIkToolTest() : tools_(makeTools()) {
        for (auto& t : tools_)
            if (std::string(t->name()) == "Mesh IK") tool_ = t.get();
        camera_.yaw = 0.0f;
        camera_.pitch = 0.0f;
        frameScene(camera_, doc_.scene(), 1.0f);
        panes_.emplace_back(PaneSpec{&doc_.scene(), nullptr, {}}, ScreenRect{0, 0, 600, 600}, 1.0f, 600, camera_);
    }
    ToolContext context() { return ToolContext{doc_, view_, camera_, panes_, probe_, status_, 0}; }
    void frame() {
        ToolContext ctx = context();
        tool_->update(ctx);
    }
    bool send(InputEvent::Kind kind, double x, double y, bool pressed = false, int mods = 0) {
        ToolContext ctx = context();
        InputEvent e{kind};
        e.code = GLFW_MOUSE_BUTTON_LEFT;
        e.mods = mods;
        e.pressed = pressed;
        e.x = x;
        e.y = y;
        return tool_->onInput(ctx, e);
    }
    Vec2 screenOf(int vertex) {
        const Instance& i = doc_.instance(0);
        return *panes_.front().toScreen(i.worldMatrix() * i.positions()[vertex]);
    }
    // Press on `vertex`, move by (dx, dy) in two frames, release.
    void dragVertex(int vertex, float dx, float dy, int mods = 0) {
        const Vec2 s = screenOf(vertex);
        ASSERT_TRUE(send(InputEvent::Button, s.x(), s.y(), true, mods));
        for (int k = 1; k <= 2; ++k) {
            send(InputEvent::Move, s.x() + dx * k / 2, s.y() + dy * k / 2);
            frame();
        }
        send(InputEvent::Button, s.x() + dx, s.y() + dy, false);
        frame();
    }

    CharacterPtr bar_ = meshik_scenes::bar(24, 12);
    Document doc_{bar_, "bar"};
    render::ViewOptions view_;
    render::OrbitCamera camera_;
    std::vector<PaneView> panes_;
    UiProbe probe_;
    StatusLine status_;
    std::vector<std::unique_ptr<Tool>> tools_;
    Tool* tool_ = nullptr;
};

TEST_F(MeshIkToolTest, IsInTheToolListWithItsKey) {
    ASSERT_NE(tool_, nullptr);
    ASSERT_EQ(tool_->keys().size(), 1u);
    EXPECT_STREQ(tool_->keys()[0].keyName, "e");
}

TEST_F(MeshIkToolTest, OffItLeavesTheMouseToTheCamera) {
    frame();
    const Vec2 tip = screenOf(bar_->mesh.vertexCount() - 1);
    EXPECT_FALSE(send(InputEvent::Button, tip.x(), tip.y(), true));
}

TEST_F(MeshIkToolTest, ADragIsOneUndoableEdit) {
    ToolContext ctx = context();
    tool_->onKey(ctx, tool_->keys()[0].action);  // e: on
    frame();
    const int base = 0, tip = bar_->mesh.vertexCount() - 1;
    // A click far from the mesh is the camera's.
    EXPECT_FALSE(send(InputEvent::Button, 5, 5, true));
    // Pin the base (a click), then shift-click the tip and drag it to the right.
    const Vec2 b = screenOf(base);
    ASSERT_TRUE(send(InputEvent::Button, b.x(), b.y(), true));
    send(InputEvent::Button, b.x(), b.y(), false);
    frame();
    EXPECT_FALSE(doc_.history().canUndo()) << "a click without a move edits nothing";
    const std::vector<Vec3> before = doc_.instance(0).positions();
    dragVertex(tip, 120, 0, GLFW_MOD_SHIFT);

    const std::vector<Vec3>& after = doc_.instance(0).positions();
    EXPECT_GT(after[tip].x() - before[tip].x(), 0.3f);
    EXPECT_LT((after[base] - before[base]).norm(), 1e-5f);
    EXPECT_NE(&doc_.instance(0).character(), bar_.get());
    ASSERT_TRUE(doc_.history().canUndo());
    EXPECT_EQ(doc_.history().undoLabel(), "Mesh IK drag");
    EXPECT_TRUE(doc_.modified());

    ASSERT_TRUE(doc_.undo());  // the whole drag, both frames
    EXPECT_EQ(doc_.instance(0).characterPtr(), bar_);
    EXPECT_FALSE(doc_.history().canUndo());
    frame();
    // The next drag starts from the mesh the undo brought back.
    dragVertex(tip, 0, -60);
    const std::vector<Vec3>& again = doc_.instance(0).positions();
    EXPECT_LT(std::abs(again[tip].x() - before[tip].x()), 0.05f);
    EXPECT_GT(again[tip].y() - before[tip].y(), 0.1f);
    ASSERT_TRUE(doc_.redo() == false);  // the new drag dropped the undone one
}
TEST_F(MeshIkToolTest, KeysWaitForTheEndOfADrag) {
    ToolContext ctx = context();
    tool_->onKey(ctx, tool_->keys()[0].action);
    frame();
    const Vec2 tip = screenOf(bar_->mesh.vertexCount() - 1);
    auto key = [&] {
        InputEvent e{InputEvent::Key};
        e.code = GLFW_KEY_Z;
        e.mods = GLFW_MOD_CONTROL;
        e.pressed = true;
        return tool_->onInput(ctx, e);
    };
    EXPECT_FALSE(key()) << "not dragging: ctrl+z is the viewer's";
    ASSERT_TRUE(send(InputEvent::Button, tip.x(), tip.y(), true));
    send(InputEvent::Move, tip.x() + 40, tip.y());
    frame();
    EXPECT_TRUE(key()) << "an undo in the middle of a drag";
    send(InputEvent::Button, tip.x() + 40, tip.y(), false);
    frame();
    EXPECT_FALSE(key());
}

TEST_F(MeshIkToolTest, ABoxMakesOneHandleWhoseVerticesMoveAsOne) {
    ToolContext ctx = context();
    tool_->onKey(ctx, tool_->keys()[0].action);
    frame();
    const std::vector<Vec3> before = doc_.instance(0).positions();
    Vec2 lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
    for (int v = 0; v < int(before.size()); ++v) {
        lo = lo.cwiseMin(screenOf(v));
        hi = hi.cwiseMax(screenOf(v));
    }
    // Pin the base with a click, then shift+ctrl+drag a box over the top sixth of the bar.
    const Vec2 b = screenOf(0);
    ASSERT_TRUE(send(InputEvent::Button, b.x(), b.y(), true));
    send(InputEvent::Button, b.x(), b.y(), false);
    const float boxBottom = lo.y() + (hi.y() - lo.y()) / 6;
    ASSERT_TRUE(send(InputEvent::Button, lo.x() - 10, lo.y() - 10, true, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT));
    send(InputEvent::Move, hi.x() + 10, boxBottom);
    frame();
    send(InputEvent::Button, hi.x() + 10, boxBottom, false);
    frame();
    EXPECT_FALSE(doc_.history().canUndo()) << "a box edits nothing";

    // Drag the box's vertex nearest the eye: the whole group moves with it.
    int grabbed = -1;
    for (int v = 0; v < int(before.size()); ++v)
        if (screenOf(v).y() < boxBottom - 2 &&
            (grabbed < 0 || (before[v] - panes_.front().eye()).norm() < (before[grabbed] - panes_.front().eye()).norm()))
            grabbed = v;
    ASSERT_GE(grabbed, 0);
    dragVertex(grabbed, 90, 0);
    ASSERT_TRUE(doc_.history().canUndo());
    const std::vector<Vec3>& after = doc_.instance(0).positions();
    const Vec3 moved = after[grabbed] - before[grabbed];
    ASSERT_GT(moved.norm(), 0.2f);
    int together = 0;
    for (int v = 0; v < int(before.size()); ++v)
        if ((after[v] - before[v] - moved).norm() < 1e-4f * moved.norm()) ++together;
    EXPECT_GE(together, 8) << "the box's seen vertices are one handle";
    EXPECT_LT(together, int(before.size()) / 4) << "the rest of the bar bends; it does not follow rigidly";
    EXPECT_LT((after[0] - before[0]).norm(), 1e-5f) << "the base's handle holds";
}
}  // namespace
}  // namespace marionette::app
