// The angle sliders never show "-0.000": what ImGui prints with the format they get.
#include "app/slider_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using marionette::app::angleSliderFormat;

namespace {
std::string shown(float value) {
    char text[64];
    std::snprintf(text, sizeof text, angleSliderFormat(value), value);
    return text;
}
}  // namespace

TEST(SliderFormat, NoNegativeZero) {
    EXPECT_EQ(shown(-0.0f), "0.000 rad");
    EXPECT_EQ(shown(-0.0001f), "0.000 rad");
    EXPECT_EQ(shown(-0.00049f), "0.000 rad");
    EXPECT_EQ(shown(0.0f), "0.000 rad");
    EXPECT_EQ(shown(1e-7f), "0.000 rad");
}

TEST(SliderFormat, OtherValuesAsBefore) {
    EXPECT_EQ(shown(-0.0006f), "-0.001 rad");
    EXPECT_EQ(shown(-1.25f), "-1.250 rad");
    EXPECT_EQ(shown(3.14159f), "3.142 rad");
    EXPECT_EQ(shown(0.0004f), "0.000 rad");
}
