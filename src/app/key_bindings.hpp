// The viewer's keyboard shortcuts: one table, used both to act on a key and to list the keys
// in the Help menu, so the two can never disagree.
#pragma once

#include <optional>
#include <vector>

namespace marionette::app {

enum class ViewerAction {
    ToggleAxes,          // a
    ToggleSkeletonMesh,  // s
    ToggleFloor,         // g
    ResetPose,           // r
    FrameCharacter,      // f
    ToggleSkinning,      // d: LBS <-> DQS
    ToggleSplitView,     // v: LBS | DQS side by side
    CycleWeightView,     // w: mesh colors: shading, joint hues, selected joint's heat, ...
    ToggleSmoothShading, // n
    OpenModel,           // ctrl+o
    LoadPose,            // ctrl+l
    SavePose,            // ctrl+s
    SaveBitmap,          // ctrl+p / F12
    FindJoint,           // ctrl+f: type into the joint list's filter
    Quit,                // Esc, q, ctrl+q
};

struct KeyBinding {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_* that must be held (exactly, of shift/ctrl/alt)
    ViewerAction action;
    const char* keyName;      // as shown to the user
    const char* description;
};

const std::vector<KeyBinding>& keyBindings();

// The action for a key press, or nothing when the key means nothing to the view.
std::optional<ViewerAction> actionForKey(int key, int mods);

}  // namespace marionette::app
