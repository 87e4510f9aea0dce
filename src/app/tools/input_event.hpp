// Input as the window delivered it, in order: what Tool::onInput receives. Coordinates are
// window units (x right, y down), as ImGui's and PaneView's.
#pragma once

namespace marionette::app {

struct InputEvent {
    enum Kind { Key, Button, Move, Scroll } kind;
    int code = 0;  // GLFW_KEY_* (Key) or GLFW_MOUSE_BUTTON_* (Button)
    int mods = 0;  // GLFW_MOD_* held
    bool pressed = false;  // Key: press or repeat; Button: press (false: release)
    double x = 0, y = 0;   // the cursor (Key, Button, Move); the wheel's offset (Scroll: y)
};

}  // namespace marionette::app
