// Keys as data. Every tool, and the viewer itself, lists its keyboard shortcuts in a table
// of KeyBindings; the viewer acts on a key through these tables and the Help window lists
// their union, so what a key does and what Help says can never disagree, and a test checks
// that no key means two things.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace marionette::app {

struct KeyBinding {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_* that must be held: exactly these of shift, ctrl, alt, super
    int action;               // what the owner's onKey receives
    const char* keyName;      // as shown to the user: "ctrl+shift+z"
    const char* description;  // "redo"
};

// True when a press of `key` with `mods` held triggers `binding` (caps and num lock ignored).
bool keyMatches(const KeyBinding& binding, int key, int mods);

class Tool;

// A binding with its owner: a tool, or nullptr for the viewer's own keys.
struct BoundKey {
    const KeyBinding* binding;
    Tool* owner;
    const char* ownerName;  // "Viewer", "Joints", ...
};

// The union of the viewer's keys and every tool's, in that order.
std::vector<BoundKey> allKeys(std::span<const KeyBinding> viewerKeys, std::span<Tool* const> tools);
// The first binding the press triggers, if any.
std::optional<BoundKey> findKey(std::span<const BoundKey> keys, int key, int mods);

}  // namespace marionette::app
