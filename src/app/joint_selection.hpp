// Which joints the panel shows sliders for, with the selection rules of a file list:
// a plain click selects one joint, ctrl-click adds or removes one, shift-click selects the
// range from the last plainly clicked joint (the anchor) to the clicked one, in list order.
#pragma once

#include <vector>

namespace marionette::app {

struct ClickModifiers {
    bool shift = false;
    bool ctrl = false;
};

class JointSelection {
public:
    // listOrder: the joints in the order the list shows them (each joint once).
    void click(int joint, ClickModifiers mods, const std::vector<int>& listOrder);
    void clear();
    bool contains(int joint) const;
    // Selected joints in list order.
    std::vector<int> selected(const std::vector<int>& listOrder) const;
    bool empty() const { return joints_.empty(); }

private:
    std::vector<int> joints_;  // unordered, no duplicates
    int anchor_ = -1;
};

}  // namespace marionette::app
