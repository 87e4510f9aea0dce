// The viewer's own keys (files, undo and redo, help, quit): a table like every tool's
// (tools/keys.hpp). Undo is ctrl+z; redo is ctrl+shift+z and ctrl+y.
#pragma once

#include <span>

#include "app/tools/keys.hpp"

namespace marionette::app {

enum class ViewerAction { OpenModel, LoadPose, SavePose, SaveBitmap, Undo, Redo, Help, Quit };

std::span<const KeyBinding> viewerKeys();

}  // namespace marionette::app
