#include "app/document/selection.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

// The list shows joints in tree order, not index order.
const std::vector<int> kList = {0, 3, 1, 4, 2};

JointRef at(int joint, int instance = 0) { return {instance, joint}; }

TEST(Selection, APlainClickSelectsOnlyThatJointAndItsInstance) {
    Selection s;
    s.click(at(3, 1), {}, kList);
    s.click(at(4, 1), {}, kList);
    EXPECT_EQ(s.jointsOf(1, kList), std::vector<int>{4});
    EXPECT_EQ(s.instance(), 1);
}

TEST(Selection, CtrlClickAddsAndRemoves) {
    Selection s;
    s.click(at(3), {}, kList);
    s.click(at(2), {.ctrl = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), (std::vector<int>{3, 2}));
    s.click(at(3), {.ctrl = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), std::vector<int>{2});
}

TEST(Selection, ShiftClickSelectsTheRangeInListOrder) {
    Selection s;
    s.click(at(3), {}, kList);
    s.click(at(4), {.shift = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), (std::vector<int>{3, 1, 4}));
    // Another shift-click pivots on the same anchor, replacing the range.
    s.click(at(0), {.shift = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), (std::vector<int>{0, 3}));
}

TEST(Selection, CtrlShiftClickAddsARange) {
    Selection s;
    s.click(at(2), {}, kList);
    s.click(at(0), {.ctrl = true}, kList);  // anchor moves to 0
    s.click(at(1), {.shift = true, .ctrl = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), (std::vector<int>{0, 3, 1, 2}));
}

TEST(Selection, ShiftClickWithNoAnchorAddsOneJoint) {
    Selection s;
    s.click(at(1), {.shift = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), std::vector<int>{1});
}

TEST(Selection, ARangeNeverSpansInstances) {
    Selection s;
    s.click(at(3, 0), {}, kList);
    s.click(at(4, 1), {.shift = true}, kList);  // the anchor is another instance's joint
    EXPECT_EQ(s.joints(), (std::vector<JointRef>{at(3, 0), at(4, 1)}));
}

TEST(Selection, ClearForgetsTheAnchorToo) {
    Selection s;
    s.click(at(3), {}, kList);
    s.clear();
    EXPECT_TRUE(s.empty());
    s.click(at(2), {.shift = true}, kList);
    EXPECT_EQ(s.jointsOf(0, kList), std::vector<int>{2});
}

TEST(Selection, JointsNotInTheListAreIgnored) {
    Selection s;
    s.click(at(9), {}, kList);
    EXPECT_TRUE(s.empty());
}

TEST(Selection, FollowsInstancesInsertedAndRemoved) {
    Selection s;
    s.reset(3);
    s.set({at(1, 0), at(2, 1), at(0, 2)});
    s.setInstance(2);
    s.instanceInserted(1);  // old 1 and 2 become 2 and 3
    EXPECT_EQ(s.joints(), (std::vector<JointRef>{at(1, 0), at(2, 2), at(0, 3)}));
    EXPECT_EQ(s.instance(), 3);
    s.instanceRemoved(2, 3);  // the joint of the removed instance goes
    EXPECT_EQ(s.joints(), (std::vector<JointRef>{at(1, 0), at(0, 2)}));
    EXPECT_EQ(s.instance(), 2);
    s.instanceRemoved(2, 2);  // the active one goes: its neighbour becomes active
    EXPECT_EQ(s.instance(), 1);
    s.instanceRemoved(0, 1);
    s.instanceRemoved(0, 0);
    EXPECT_EQ(s.instance(), -1);
    EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace marionette::app
