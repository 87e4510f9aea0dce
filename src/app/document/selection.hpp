// What the user has selected: joints of instances (JointRef, so a selection can span several
// characters) and one instance, the active one, whose joints the joint list shows and which
// File > Save pose saves. Not an edit: selecting is never undone, and never marks the
// document modified.
//
// The click rules are a file list's: a plain click selects one joint; ctrl-click adds or
// removes one; shift-click selects the range, in list order, from the last plainly clicked
// joint (the anchor) of the same instance to the clicked one.
#pragma once

#include <span>
#include <vector>

#include "core/scene/scene.hpp"

namespace marionette::app {

struct ClickModifiers {
    bool shift = false;
    bool ctrl = false;
};

class Selection {
public:
    // The active instance, -1 when the scene is empty.
    int instance() const { return instance_; }
    // Makes `instance` active; its joints stay selected, so do the others'.
    void setInstance(int instance) { instance_ = instance; }

    // Selected joints, in the order they were added.
    const std::vector<JointRef>& joints() const { return joints_; }
    bool empty() const { return joints_.empty(); }
    bool contains(JointRef joint) const;
    // The selected joints of `instance`, in `listOrder` (that instance's joints as a list shows them).
    std::vector<int> jointsOf(int instance, std::span<const int> listOrder) const;

    // A click on `joint` in a list that shows joint.instance's joints in `listOrder` (or on
    // the joint in the 3D view: pass the same order). Also makes its instance active.
    void click(JointRef joint, ClickModifiers mods, std::span<const int> listOrder);
    // Replaces the selection (IK handles, picking, a filter's "select all").
    void set(std::vector<JointRef> joints);
    void clear();
    // Everything about the instances, for a new scene of `instanceCount` instances.
    void reset(int instanceCount);

    // Keep references right when the scene's list of instances changes.
    void instanceInserted(int index);
    // instancesLeft: how many the scene has after the removal (the active one moves to a neighbour).
    void instanceRemoved(int index, int instancesLeft);

    friend bool operator==(const Selection&, const Selection&) = default;

private:
    std::vector<JointRef> joints_;  // no duplicates
    JointRef anchor_;
    int instance_ = -1;
};

}  // namespace marionette::app
