#include "app/key_bindings.hpp"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace marionette::app {
namespace {

TEST(KeyBindings, TheAssignmentsKeys) {
    EXPECT_EQ(actionForKey(GLFW_KEY_A, 0), ViewerAction::ToggleAxes);
    EXPECT_EQ(actionForKey(GLFW_KEY_S, 0), ViewerAction::ToggleSkeletonMesh);
}

TEST(KeyBindings, WhatUsersExpect) {
    EXPECT_EQ(actionForKey(GLFW_KEY_ESCAPE, 0), ViewerAction::Quit);
    EXPECT_EQ(actionForKey(GLFW_KEY_Q, GLFW_MOD_CONTROL), ViewerAction::Quit);
    EXPECT_EQ(actionForKey(GLFW_KEY_R, 0), ViewerAction::ResetPose);
    EXPECT_EQ(actionForKey(GLFW_KEY_F, 0), ViewerAction::FrameCharacter);
    EXPECT_EQ(actionForKey(GLFW_KEY_S, GLFW_MOD_CONTROL), ViewerAction::SavePose);
    EXPECT_EQ(actionForKey(GLFW_KEY_O, GLFW_MOD_CONTROL), ViewerAction::OpenModel);
}

TEST(KeyBindings, ModifiersMustMatchButLockKeysDoNotMatter) {
    EXPECT_EQ(actionForKey(GLFW_KEY_A, GLFW_MOD_CAPS_LOCK | GLFW_MOD_NUM_LOCK), ViewerAction::ToggleAxes);
    EXPECT_EQ(actionForKey(GLFW_KEY_A, GLFW_MOD_CONTROL), std::nullopt);
    EXPECT_EQ(actionForKey(GLFW_KEY_O, 0), std::nullopt);
    EXPECT_EQ(actionForKey(GLFW_KEY_Z, 0), std::nullopt);
}

TEST(KeyBindings, NoKeyMeansTwoThings) {
    std::set<std::pair<int, int>> seen;
    for (const auto& b : keyBindings())
        EXPECT_TRUE(seen.insert({b.key, b.mods}).second) << b.keyName << " is bound twice";
}

}  // namespace
}  // namespace marionette::app
