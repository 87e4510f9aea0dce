// The joint palette stays readable for color-blind viewers: any two of its colors are far
// apart in CIELAB for normal vision and under simulated protanopia, deuteranopia and
// tritanopia (Machado, Oliveira and Fernandes 2009, severity 1, in linear RGB).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "render/weight_colors.hpp"

namespace marionette::render {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;
const Matrix kNormal = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const Matrix kProtanopia = {{{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}}};
const Matrix kDeuteranopia = {{{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}}};
const Matrix kTritanopia = {{{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// sRGB in [0, 1] as seen through `vision`, in CIELAB (D65).
std::array<double, 3> lab(const Vec3& srgb, const Matrix& vision) {
    const double l[3] = {linear(srgb.x()), linear(srgb.y()), linear(srgb.z())};
    double s[3];
    for (int i = 0; i < 3; ++i) s[i] = std::clamp(vision[i][0] * l[0] + vision[i][1] * l[1] + vision[i][2] * l[2], 0.0, 1.0);
    const double x = (0.4124 * s[0] + 0.3576 * s[1] + 0.1805 * s[2]) / 0.95047;
    const double y = 0.2126 * s[0] + 0.7152 * s[1] + 0.0722 * s[2];
    const double z = (0.0193 * s[0] + 0.1192 * s[1] + 0.9505 * s[2]) / 1.08883;
    auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
    return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(JointPalette, HasEnoughColorsForASmallRig) { EXPECT_GE(jointPaletteSize(), 12); }

TEST(JointPalette, AnyTwoColorsStayApartForEveryKindOfVision) {
    const int n = jointPaletteSize();
    const std::pair<const char*, const Matrix*> visions[] = {
        {"normal vision", &kNormal}, {"protanopia", &kProtanopia}, {"deuteranopia", &kDeuteranopia}, {"tritanopia", &kTritanopia}};
    for (const auto& [name, vision] : visions)
        for (int a = 0; a < n; ++a)
            for (int b = a + 1; b < n; ++b) {
                const double d = distance(lab(jointColor(a, n), *vision), lab(jointColor(b, n), *vision));
                EXPECT_GE(d, 14.0) << "joints " << a << " and " << b << " look alike under " << name << " (CIELAB distance " << d << ")";
            }
}

TEST(JointPalette, ColorsAreLightEnoughToShowShading) {
    for (int j = 0; j < jointPaletteSize(); ++j) EXPECT_GE(lab(jointColor(j, 18), kNormal)[0], 40.0) << "joint " << j;
}

TEST(JointPalette, RepeatsPastItsSize) {
    const int n = jointPaletteSize();
    EXPECT_EQ(jointColor(n + 3, 2 * n), jointColor(3, 2 * n));
}

}  // namespace
}  // namespace marionette::render
