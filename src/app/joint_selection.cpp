#include "app/joint_selection.hpp"

#include <algorithm>

namespace marionette::app {

namespace {
int positionIn(const std::vector<int>& order, int joint) {
    const auto it = std::find(order.begin(), order.end(), joint);
    return it == order.end() ? -1 : static_cast<int>(it - order.begin());
}
}  // namespace

void JointSelection::click(int joint, ClickModifiers mods, const std::vector<int>& listOrder) {
    const int to = positionIn(listOrder, joint);
    if (to < 0) return;
    const int from = positionIn(listOrder, anchor_);
    if (mods.shift && from >= 0) {
        // A range replaces the selection, or extends it when ctrl is held too.
        if (!mods.ctrl) joints_.clear();
        for (int i = std::min(from, to); i <= std::max(from, to); ++i)
            if (!contains(listOrder[i])) joints_.push_back(listOrder[i]);
        return;  // the anchor stays, so successive shift-clicks pivot on it
    }
    if (mods.ctrl || mods.shift) {
        const auto it = std::find(joints_.begin(), joints_.end(), joint);
        if (it != joints_.end()) joints_.erase(it);
        else joints_.push_back(joint);
    } else {
        joints_.assign(1, joint);
    }
    anchor_ = joint;
}

void JointSelection::clear() {
    joints_.clear();
    anchor_ = -1;
}

bool JointSelection::contains(int joint) const {
    return std::find(joints_.begin(), joints_.end(), joint) != joints_.end();
}

std::vector<int> JointSelection::selected(const std::vector<int>& listOrder) const {
    std::vector<int> out;
    for (int j : listOrder)
        if (contains(j)) out.push_back(j);
    return out;
}

}  // namespace marionette::app
