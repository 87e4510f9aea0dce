#include "app/joint_selection.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

// The list shows joints in tree order, not index order.
const std::vector<int> kList = {0, 3, 1, 4, 2};

TEST(JointSelection, APlainClickSelectsOnlyThatJoint) {
    JointSelection s;
    s.click(3, {}, kList);
    s.click(4, {}, kList);
    EXPECT_EQ(s.selected(kList), std::vector<int>{4});
}

TEST(JointSelection, CtrlClickAddsAndRemoves) {
    JointSelection s;
    s.click(3, {}, kList);
    s.click(2, {.ctrl = true}, kList);
    EXPECT_EQ(s.selected(kList), (std::vector<int>{3, 2}));
    s.click(3, {.ctrl = true}, kList);
    EXPECT_EQ(s.selected(kList), std::vector<int>{2});
}

TEST(JointSelection, ShiftClickSelectsTheRangeInListOrder) {
    JointSelection s;
    s.click(3, {}, kList);
    s.click(4, {.shift = true}, kList);
    EXPECT_EQ(s.selected(kList), (std::vector<int>{3, 1, 4}));
    // Another shift-click pivots on the same anchor, replacing the range.
    s.click(0, {.shift = true}, kList);
    EXPECT_EQ(s.selected(kList), (std::vector<int>{0, 3}));
}

TEST(JointSelection, CtrlShiftClickAddsARange) {
    JointSelection s;
    s.click(2, {}, kList);
    s.click(0, {.ctrl = true}, kList);  // anchor moves to 0
    s.click(1, {.shift = true, .ctrl = true}, kList);
    EXPECT_EQ(s.selected(kList), (std::vector<int>{0, 3, 1, 2}));
}

TEST(JointSelection, ShiftClickWithNoAnchorAddsOneJoint) {
    JointSelection s;
    s.click(1, {.shift = true}, kList);
    EXPECT_EQ(s.selected(kList), std::vector<int>{1});
}

TEST(JointSelection, ClearForgetsTheAnchorToo) {
    JointSelection s;
    s.click(3, {}, kList);
    s.clear();
    EXPECT_TRUE(s.empty());
    s.click(2, {.shift = true}, kList);
    EXPECT_EQ(s.selected(kList), std::vector<int>{2});
}

TEST(JointSelection, JointsNotInTheListAreIgnored) {
    JointSelection s;
    s.click(9, {}, kList);
    EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace marionette::app
