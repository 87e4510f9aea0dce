// The tools through the Tool interface, without a window: the key tables (one union, no key
// bound twice, every tool's keys in it), and what the keys do to the document, the view
// options and the panes.
#include "app/tools/tool.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>

#include "app/document/pose_commands.hpp"
#include "app/tools/tool_list.hpp"
#include "app/viewer_keys.hpp"
#include "core/builtin/builtin_characters.hpp"
#include "render/color_modes.hpp"

namespace marionette::app {
namespace {

class ToolsTest : public ::testing::Test {
protected:
    ToolsTest() : tools_(makeTools()) {
        for (const auto& t : tools_) pointers_.push_back(t.get());
        keys_ = allKeys(viewerKeys(), pointers_);
    }
    ToolContext context() { return ToolContext{doc_, view_, camera_, {}, probe_, status_, 0}; }
    // A press of the key named `name` ("v", "ctrl+z"), as the viewer routes it.
    void press(const std::string& name) {
        for (const BoundKey& k : keys_) {
            if (name != k.binding->keyName) continue;
            ASSERT_NE(k.owner, nullptr) << name << " is the viewer's own key";
            ToolContext ctx = context();
            k.owner->onKey(ctx, k.binding->action);
            return;
        }
        FAIL() << "no tool binds " << name;
    }
    std::vector<PaneSpec> panes() {
        std::vector<PaneSpec> p{{&doc_.scene(), view_.methodOverride, {}}};
        ToolContext ctx = context();
        for (const auto& t : tools_) t->layoutPanes(ctx, p);
        return p;
    }

    Document doc_{makeBuiltinCharacter("humanoid"), "humanoid"};
    render::ViewOptions view_;
    render::OrbitCamera camera_;
    UiProbe probe_;
    StatusLine status_;
    std::vector<std::unique_ptr<Tool>> tools_;
    std::vector<Tool*> pointers_;
    std::vector<BoundKey> keys_;
};

TEST_F(ToolsTest, EachToolHasItsOwnName) {
    std::set<std::string> names;
    for (const Tool* t : pointers_) EXPECT_TRUE(names.insert(t->name()).second) << t->name() << " twice";
    for (const char* expected : {"Joints", "View", "Split view", "Weights"}) EXPECT_TRUE(names.count(expected)) << expected;
}

TEST_F(ToolsTest, NoKeyMeansTwoThings) {
    std::set<std::pair<int, int>> seen;
    std::set<std::string> names;
    for (const BoundKey& k : keys_) {
        EXPECT_TRUE(seen.insert({k.binding->key, k.binding->mods}).second)
            << k.binding->keyName << " (" << k.ownerName << ") is bound twice";
        EXPECT_TRUE(names.insert(k.binding->keyName).second) << k.binding->keyName << " is named twice";
    }
}

TEST_F(ToolsTest, TheKeyTableIsEveryToolsKeysAndTheViewers) {
    std::size_t expected = viewerKeys().size();
    for (const Tool* t : pointers_) expected += t->keys().size();
    EXPECT_EQ(keys_.size(), expected);
    for (const Tool* t : pointers_)
        for (const KeyBinding& k : t->keys()) {
            const auto found = findKey(keys_, k.key, k.mods);
            ASSERT_TRUE(found) << k.keyName;
            EXPECT_EQ(found->owner, t);
        }
}

TEST_F(ToolsTest, UndoAndRedoKeys) {
    auto action = [&](int key, int mods) {
        const auto k = findKey(keys_, key, mods);
        EXPECT_TRUE(k && !k->owner);
        return k ? static_cast<ViewerAction>(k->binding->action) : ViewerAction::Help;
    };
    EXPECT_EQ(action(GLFW_KEY_Z, GLFW_MOD_CONTROL), ViewerAction::Undo);
    EXPECT_EQ(action(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT), ViewerAction::Redo);
    EXPECT_EQ(action(GLFW_KEY_Y, GLFW_MOD_CONTROL), ViewerAction::Redo);
    // Caps lock and num lock do not change what a shortcut means; other modifiers do.
    EXPECT_EQ(action(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_CAPS_LOCK | GLFW_MOD_NUM_LOCK), ViewerAction::Undo);
    EXPECT_FALSE(findKey(keys_, GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_ALT));
    EXPECT_FALSE(findKey(keys_, GLFW_KEY_ESCAPE, 0)) << "Esc closes menus and dialogs; it never quits";
}

TEST_F(ToolsTest, TheAssignmentsKeys) {
    press("s");
    EXPECT_TRUE(view_.showSkeleton);
    EXPECT_FALSE(view_.showMesh);
    press("s");
    EXPECT_TRUE(view_.showMesh);
    press("a");
    EXPECT_TRUE(view_.showAxes);
}

TEST_F(ToolsTest, XShowsTheSkeletonOverTheMesh) {
    press("x");
    EXPECT_TRUE(view_.showMesh && view_.showSkeleton);
    press("x");
    EXPECT_TRUE(view_.showMesh && !view_.showSkeleton);
}

TEST_F(ToolsTest, TTurnsTexturesOffAndOn) {
    ASSERT_TRUE(view_.showTextures);
    press("t");
    EXPECT_FALSE(view_.showTextures);
    EXPECT_FALSE(doc_.history().canUndo()) << "a view option is not an edit";
    press("t");
    EXPECT_TRUE(view_.showTextures);
}

TEST_F(ToolsTest, ResetIsOneUndoableEdit) {
    Pose bent = doc_.instance(0).pose();
    setJointEuler(doc_.instance(0).character().skeleton, bent, 3, Vec3(0.4f, 0, 0));
    setJointEuler(doc_.instance(0).character().skeleton, bent, 7, Vec3(0, 0.2f, 0));
    doc_.perform(PoseEdit::toPose(doc_, 0, bent, "Bend"));
    press("r");
    EXPECT_TRUE(isRestPose(doc_.instance(0).character().skeleton, doc_.instance(0).pose()));
    EXPECT_EQ(doc_.history().undoLabel(), "Reset pose");
    EXPECT_EQ(doc_.history().undoCount(), 2u);
    doc_.undo();
    EXPECT_TRUE(doc_.instance(0).pose().nearlyEquals(bent, 0));
}

TEST_F(ToolsTest, DStepsThroughTheMethodTable) {
    const auto methods = skinningMethods();
    for (std::size_t n = 1; n <= methods.size(); ++n) {
        press("d");
        EXPECT_EQ(view_.methodOverride, methods[n % methods.size()]);
        EXPECT_EQ(panes().front().method, view_.methodOverride);
    }
}

TEST_F(ToolsTest, WStepsThroughTheColorModeTable) {
    const auto modes = render::colorModes();
    for (std::size_t n = 1; n <= modes.size(); ++n) {
        press("w");
        EXPECT_EQ(view_.colorMode, modes[n % modes.size()].mode);
    }
}

TEST_F(ToolsTest, VSplitsThePaneIntoTheTablesFirstMethodsEachLabeled) {
    ASSERT_EQ(panes().size(), 1u);
    press("v");
    const auto split = panes();
    ASSERT_EQ(split.size(), 2u);
    for (std::size_t i = 0; i < split.size(); ++i) {
        EXPECT_EQ(split[i].method, skinningMethods()[i]);
        EXPECT_EQ(split[i].scene, &doc_.scene());
        EXPECT_EQ(PaneView(split[i], {}, 1, 1, camera_).label(), skinningMethods()[i]->shortLabel);
    }
    press("v");
    EXPECT_EQ(panes().size(), 1u);
}

}  // namespace
}  // namespace marionette::app
