#include "render/weight_colors.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "render/color_modes.hpp"

namespace marionette::render {

namespace {
// Twelve colors taken from Okabe and Ito's palette and Paul Tol's bright, muted and light
// schemes (both designed to stay apart for color-blind readers), in an order chosen so that
// every prefix keeps its colors as far apart as it can: CIELAB distance at least 14 between
// any two of the twelve, for normal vision and for simulated protanopia, deuteranopia and
// tritanopia (Machado et al. 2009). tests/render/joint_palette_test.cpp checks it. Colors
// darker than L* 40 were left out: they lose the mesh's shading.
constexpr unsigned kJointPalette[] = {
    0xCC79A7,  // reddish purple (Okabe-Ito)
    0xCC3311,  // red (Tol vibrant)
    0xF0E442,  // yellow (Okabe-Ito)
    0x99DDFF,  // light cyan (Tol light)
    0x0077BB,  // blue (Tol vibrant)
    0xEE6677,  // red (Tol bright)
    0xAAAA00,  // olive (Tol light)
    0xAA3377,  // purple (Tol bright)
    0x77AADD,  // light blue (Tol light)
    0xFFAABB,  // pink (Tol light)
    0xEE8866,  // orange (Tol light)
    0x228833,  // green (Tol bright)
};

Vec3 fromHex(unsigned rgb) {
    return Vec3(float((rgb >> 16) & 0xFF), float((rgb >> 8) & 0xFF), float(rgb & 0xFF)) / 255.0f;
}
}  // namespace

int jointPaletteSize() { return int(std::size(kJointPalette)); }

Vec3 jointColor(int joint, int /*jointCount*/) {
    // Consecutive joints (often parent and child) get colors far apart; past twelve joints
    // the palette repeats (the legend names each joint).
    const int n = jointPaletteSize();
    return fromHex(kJointPalette[((joint % n) + n) % n]);
}

Vec3 heatColor(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    // Blue -> cyan -> green -> yellow -> red, piecewise linear through five stops.
    static const Vec3 stops[] = {{0.10f, 0.15f, 0.60f}, {0.10f, 0.65f, 0.90f}, {0.20f, 0.80f, 0.30f},
                                 {0.95f, 0.85f, 0.15f}, {0.85f, 0.10f, 0.10f}};
    const float x = t * 4.0f;
    const int i = std::min(static_cast<int>(x), 3);
    const float f = x - i;
    return (1 - f) * stops[i] + f * stops[i + 1];
}

Vec3 influenceCountColor(int count, int maxCount) {
    if (maxCount <= 1) return heatColor(0.0f);
    return heatColor(float(std::clamp(count, 1, maxCount) - 1) / float(maxCount - 1));
}

std::vector<Vec3> vertexColors(const Character& c, ColorMode mode, int heatJoint, const Vec3& plain) {
    std::vector<Vec3> colors;
    colorModeInfo(mode).colors({c, c.mesh.positions, heatJoint, plain}, colors);
    return colors;
}

Legend legendFor(const Character& c, ColorMode mode, int heatJoint) {
    return colorModeInfo(mode).legend({c, c.mesh.positions, heatJoint, Vec3::Zero()});
}

}  // namespace marionette::render
