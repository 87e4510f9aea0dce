// The interactive viewer: one window with the 3D view and a panel (joint list, angle
// sliders, view and weight options), driven by mouse and keyboard. Returns when the user quits.
#pragma once

#include <string>

#include "core/anim/clip.hpp"
#include "core/rig/character.hpp"

namespace marionette::app {

struct ViewerOptions {
    int width = 1280;
    int height = 800;
    // Where the File dialogs start and what the title calls the character.
    std::string sourceLabel;
    // A pose to start from (empty: the bind pose); bad files are reported in the window.
    std::string posePath;
    // A clip to play (view --anim, or MODEL's own motion), at `time` to start with.
    ClipPtr clip;
    float time = 0;
};

// Throws NoDisplayError (gl_window.hpp) when there is no screen to open the window on.
void runViewer(CharacterPtr character, const ViewerOptions& options);

}  // namespace marionette::app
