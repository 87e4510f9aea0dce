#include "app/status_line.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

TEST(StatusLine, InformationClearsItselfAfterAWhile) {
    StatusLine s;
    s.setTime(100.0);
    s.info("saved pose p.pose");
    EXPECT_NEAR(s.secondsLeft(), StatusLine::kInfoSeconds, 1e-9);
    s.setTime(100.0 + StatusLine::kInfoSeconds - 0.1);
    EXPECT_EQ(s.text(), "saved pose p.pose");
    s.setTime(100.0 + StatusLine::kInfoSeconds);
    EXPECT_TRUE(s.empty());
}

TEST(StatusLine, ErrorsStayUntilReplacedOrDismissed) {
    StatusLine s;
    s.setTime(5.0);
    s.error("bad.skel:2: parent 7 out of range");
    s.setTime(500.0);
    EXPECT_EQ(s.kind(), StatusLine::Kind::Error);
    EXPECT_FALSE(s.empty());
    EXPECT_LT(s.secondsLeft(), 0);
    s.info("opened humanoid");
    EXPECT_EQ(s.kind(), StatusLine::Kind::Info);
    s.warning("weights: 3 vertices have none");
    s.dismiss();
    EXPECT_TRUE(s.empty());
}

}  // namespace
}  // namespace marionette::app
