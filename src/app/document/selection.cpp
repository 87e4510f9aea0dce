#include "app/document/selection.hpp"

#include <algorithm>

namespace marionette::app {

namespace {
int positionIn(std::span<const int> order, int joint) {
    const auto it = std::find(order.begin(), order.end(), joint);
    return it == order.end() ? -1 : static_cast<int>(it - order.begin());
}
}  // namespace

bool Selection::contains(JointRef joint) const {
    return std::find(joints_.begin(), joints_.end(), joint) != joints_.end();
}

std::vector<int> Selection::jointsOf(int instance, std::span<const int> listOrder) const {
    std::vector<int> out;
    for (int j : listOrder)
        if (contains({instance, j})) out.push_back(j);
    return out;
}

void Selection::click(JointRef joint, ClickModifiers mods, std::span<const int> listOrder) {
    const int to = positionIn(listOrder, joint.joint);
    if (!joint.valid() || to < 0) return;
    instance_ = joint.instance;
    const int from = anchor_.instance == joint.instance ? positionIn(listOrder, anchor_.joint) : -1;
    if (mods.shift && from >= 0) {
        // A range replaces the selection, or extends it when ctrl is held too.
        if (!mods.ctrl) joints_.clear();
        for (int i = std::min(from, to); i <= std::max(from, to); ++i)
            if (!contains({joint.instance, listOrder[i]})) joints_.push_back({joint.instance, listOrder[i]});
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

void Selection::set(std::vector<JointRef> joints) {
    joints_.clear();
    for (const JointRef& r : joints)
        if (r.valid() && !contains(r)) joints_.push_back(r);
    anchor_ = joints_.empty() ? JointRef{} : joints_.back();
    if (!joints_.empty()) instance_ = joints_.back().instance;
}

void Selection::clear() {
    joints_.clear();
    anchor_ = {};
}

void Selection::reset(int instanceCount) {
    clear();
    instance_ = instanceCount > 0 ? 0 : -1;
}

void Selection::instanceInserted(int index) {
    auto shift = [index](JointRef& r) {
        if (r.instance >= index) ++r.instance;
    };
    for (JointRef& r : joints_) shift(r);
    shift(anchor_);
    if (instance_ >= index) ++instance_;
    if (instance_ < 0) instance_ = index;
}

void Selection::instanceRemoved(int index, int instancesLeft) {
    std::erase_if(joints_, [index](const JointRef& r) { return r.instance == index; });
    for (JointRef& r : joints_)
        if (r.instance > index) --r.instance;
    if (anchor_.instance == index) anchor_ = {};
    else if (anchor_.instance > index) --anchor_.instance;
    if (instance_ > index) --instance_;
    else if (instance_ == index) instance_ = instancesLeft == 0 ? -1 : std::min(index, instancesLeft - 1);
}

}  // namespace marionette::app
