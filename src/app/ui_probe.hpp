// A test hook. With MARIONETTE_VIEWER_PROBE=FILE in the environment, the viewer writes to FILE
// after each frame what a test needs to drive the real window with real input and check it:
// a few state lines, and the window-coordinate rectangles of named widgets (so a test can
// click a joint's name or drag a slider without guessing where they are). Without the
// variable, every call returns at once.
//
// The file is rewritten (atomically) only when its content changes:
//     state view skeleton
//     item joint:l_elbow 12 340 180 357        x0 y0 x1 y1, window coordinates
#pragma once

#include <string>

namespace marionette::app {

class UiProbe {
public:
    UiProbe();
    bool enabled() const { return !path_.empty(); }

    void beginFrame();
    // The rectangle of the ImGui item submitted last.
    void item(const std::string& name);
    void state(const std::string& key, const std::string& value);
    void endFrame();

private:
    std::string path_;
    std::string frame_;    // what this frame recorded
    std::string written_;  // what the file holds
};

}  // namespace marionette::app
