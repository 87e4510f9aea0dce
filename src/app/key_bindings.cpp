#include "app/key_bindings.hpp"

#include <GLFW/glfw3.h>

namespace marionette::app {

const std::vector<KeyBinding>& keyBindings() {
    static const std::vector<KeyBinding> table = {
        {GLFW_KEY_A, 0, ViewerAction::ToggleAxes, "a", "show or hide the world axes"},
        {GLFW_KEY_S, 0, ViewerAction::ToggleSkeletonMesh, "s", "switch between skeleton and mesh"},
        {GLFW_KEY_G, 0, ViewerAction::ToggleFloor, "g", "show or hide the floor grid"},
        {GLFW_KEY_R, 0, ViewerAction::ResetPose, "r", "reset the pose (bind pose)"},
        {GLFW_KEY_F, 0, ViewerAction::FrameCharacter, "f", "frame the character"},
        {GLFW_KEY_D, 0, ViewerAction::ToggleSkinning, "d", "skinning: linear blend <-> dual quaternion"},
        {GLFW_KEY_V, 0, ViewerAction::ToggleSplitView, "v", "split view: LBS | DQS"},
        {GLFW_KEY_W, 0, ViewerAction::CycleWeightView, "w", "next weight coloring"},
        {GLFW_KEY_N, 0, ViewerAction::ToggleSmoothShading, "n", "flat <-> smooth shading"},
        {GLFW_KEY_O, GLFW_MOD_CONTROL, ViewerAction::OpenModel, "ctrl+o", "open a model"},
        {GLFW_KEY_L, GLFW_MOD_CONTROL, ViewerAction::LoadPose, "ctrl+l", "load a pose"},
        {GLFW_KEY_S, GLFW_MOD_CONTROL, ViewerAction::SavePose, "ctrl+s", "save the pose"},
        {GLFW_KEY_P, GLFW_MOD_CONTROL, ViewerAction::SaveBitmap, "ctrl+p", "save bitmap file (PNG or JPEG)"},
        {GLFW_KEY_F, GLFW_MOD_CONTROL, ViewerAction::FindJoint, "ctrl+f", "find a joint by name"},
        {GLFW_KEY_F12, 0, ViewerAction::SaveBitmap, "F12", "save bitmap file"},
        {GLFW_KEY_ESCAPE, 0, ViewerAction::Quit, "Esc", "quit"},
        {GLFW_KEY_Q, 0, ViewerAction::Quit, "q", "quit"},
        {GLFW_KEY_Q, GLFW_MOD_CONTROL, ViewerAction::Quit, "ctrl+q", "quit"},
    };
    return table;
}

std::optional<ViewerAction> actionForKey(int key, int mods) {
    // Caps lock and num lock do not change what a shortcut means.
    const int held = mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER);
    for (const auto& b : keyBindings())
        if (b.key == key && b.mods == held) return b.action;
    return std::nullopt;
}

}  // namespace marionette::app
