#include "app/viewer_keys.hpp"

#include <GLFW/glfw3.h>

namespace marionette::app {

namespace {
constexpr int kCtrl = GLFW_MOD_CONTROL, kShift = GLFW_MOD_SHIFT;
constexpr int of(ViewerAction a) { return static_cast<int>(a); }

const KeyBinding kKeys[] = {
    {GLFW_KEY_O, kCtrl, of(ViewerAction::OpenModel), "ctrl+o", "open a model (or drop its file on the window)"},
    {GLFW_KEY_L, kCtrl, of(ViewerAction::LoadPose), "ctrl+l", "load a pose"},
    {GLFW_KEY_S, kCtrl, of(ViewerAction::SavePose), "ctrl+s", "save the pose"},
    {GLFW_KEY_P, kCtrl, of(ViewerAction::SaveBitmap), "ctrl+p", "save bitmap file (PNG or JPEG)"},
    {GLFW_KEY_F12, 0, of(ViewerAction::SaveBitmap), "F12", "save bitmap file"},
    {GLFW_KEY_Z, kCtrl, of(ViewerAction::Undo), "ctrl+z", "undo"},
    {GLFW_KEY_Z, kCtrl | kShift, of(ViewerAction::Redo), "ctrl+shift+z", "redo"},
    {GLFW_KEY_Y, kCtrl, of(ViewerAction::Redo), "ctrl+y", "redo"},
    {GLFW_KEY_F1, 0, of(ViewerAction::Help), "F1", "keys and mouse (this list)"},
    {GLFW_KEY_Q, 0, of(ViewerAction::Quit), "q", "quit (asks first if something is not saved)"},
    {GLFW_KEY_Q, kCtrl, of(ViewerAction::Quit), "ctrl+q", "quit"},
};
}  // namespace

std::span<const KeyBinding> viewerKeys() { return kKeys; }

}  // namespace marionette::app
