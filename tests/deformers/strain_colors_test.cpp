// The strain color mode: cold everywhere at rest, hot where the pose stretches or squeezes
// edges, the same scale for every method, a continuous legend.
#include <gtest/gtest.h>

#include "core/metrics/deformation_metrics.hpp"
#include "core/skinning/tube_rig.hpp"
#include "render/color_modes.hpp"
#include "render/strain_colors.hpp"
#include "render/weight_colors.hpp"

using namespace marionette;
using namespace marionette::render;

TEST(StrainColors, ColdAtRestHotWhereStretched) {
    const CharacterPtr c = makeTubeRig({});
    const ColorModeInfo* mode = findColorMode("strain");
    ASSERT_NE(mode, nullptr);
    EXPECT_TRUE(mode->dependsOnPose);
    std::vector<Vec3> colors;
    mode->colors({*c, c->mesh.positions}, colors);
    ASSERT_EQ(colors.size(), c->mesh.positions.size());
    for (const Vec3& col : colors) ASSERT_TRUE(col.isApprox(heatColor(0.0f))) << col.transpose();

    // Stretch the last third of the tube by kStrainScale along its axis: its vertices go to
    // the top of the scale, the first third stays cold.
    std::vector<Vec3> posed = c->mesh.positions;
    for (Vec3& p : posed)
        if (p.x() > 2.0f) p.x() = 2.0f + (p.x() - 2.0f) * (1.0f + 3 * kStrainScale);
    mode->colors({*c, posed}, colors);
    int hot = 0, cold = 0;
    for (std::size_t v = 0; v < posed.size(); ++v) {
        if (c->mesh.positions[v].x() > 2.2f) hot += colors[v].isApprox(heatColor(1.0f));
        if (c->mesh.positions[v].x() < 1.0f) cold += colors[v].isApprox(heatColor(0.0f));
    }
    EXPECT_GT(hot, 100);
    EXPECT_GT(cold, 100);
}

TEST(StrainColors, WithoutAPoseEverythingIsCold) {
    const CharacterPtr c = makeTubeRig({});
    std::vector<Vec3> colors;
    strainColors({*c, {}}, colors);
    ASSERT_EQ(colors.size(), c->mesh.positions.size());
    for (const Vec3& col : colors) ASSERT_TRUE(col.isApprox(heatColor(0.0f)));
}

TEST(StrainColors, TheLegendIsARampInPercent) {
    const CharacterPtr c = makeTubeRig({});
    const Legend legend = strainLegend({*c, {}});
    EXPECT_TRUE(legend.continuous);
    ASSERT_EQ(legend.entries.size(), 5u);
    EXPECT_EQ(legend.entries.front().label, "0%");
    EXPECT_EQ(legend.entries.back().label, "20%+");
}
