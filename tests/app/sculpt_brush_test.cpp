// The Sculpt tool's brushes (app/tools/sculpt_brush.hpp): hits, falloff, grab, smooth.
#include "app/tools/sculpt_brush.hpp"

#include <gtest/gtest.h>

namespace marionette::app {
namespace {

// A 3x3 grid of vertices in the z = 0 plane, 1 apart, as 8 triangles; vertex 4 the middle.
Mesh grid() {
    Mesh m;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) m.positions.emplace_back(float(x), float(y), 0.0f);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
            const std::uint32_t a = y * 3 + x, b = a + 1, c = a + 3, d = a + 4;
            m.triangles.push_back({a, b, d});
            m.triangles.push_back({a, d, c});
        }
    return m;
}

TEST(SculptBrush, TheRayMeetsTheNearestTriangleFromEitherSide) {
    const Mesh m = grid();
    auto t = rayHitMesh(Vec3(1.2f, 0.7f, 5.0f), Vec3(0, 0, -1), m.positions, m.triangles);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 5.0f, 1e-5f);
    t = rayHitMesh(Vec3(1.2f, 0.7f, -2.0f), Vec3(0, 0, 1), m.positions, m.triangles);
    ASSERT_TRUE(t);
    EXPECT_NEAR(*t, 2.0f, 1e-5f);
    EXPECT_FALSE(rayHitMesh(Vec3(3.5f, 0.5f, 5.0f), Vec3(0, 0, -1), m.positions, m.triangles));
    EXPECT_FALSE(rayHitMesh(Vec3(1.0f, 1.0f, 5.0f), Vec3(0, 0, 1), m.positions, m.triangles));  // behind
}

TEST(SculptBrush, FalloffIsOneAtTheCenterAndZeroAtTheRim) {
    EXPECT_FLOAT_EQ(brushFalloff(0, 2), 1.0f);
    EXPECT_FLOAT_EQ(brushFalloff(1, 2), 0.5625f);  // (1 - 1/4)^2
    EXPECT_FLOAT_EQ(brushFalloff(2, 2), 0.0f);
    EXPECT_FLOAT_EQ(brushFalloff(3, 2), 0.0f);
}

TEST(SculptBrush, GrabMovesTheFootprintByItsFalloff) {
    const Mesh m = grid();
    const BrushFootprint f = brushFootprint(m.positions, Vec3(1, 1, 0), 1.5f);
    EXPECT_EQ(f.vertices.size(), 9u);  // the corners are 1.41 < 1.5 away
    std::vector<Vec3> p = m.positions;
    grab(f, m.positions, Vec3(0, 0, 2), 0.5f, p);
    EXPECT_NEAR(p[4].z(), 1.0f, 1e-6f);                                       // weight 1
    EXPECT_NEAR(p[1].z(), brushFalloff(1, 1.5f), 1e-6f);                      // weight of distance 1
    EXPECT_NEAR(p[0].z(), brushFalloff(std::sqrt(2.0f), 1.5f), 1e-6f);        // a corner
    EXPECT_EQ(p[4].x(), 1.0f);
}

TEST(SculptBrush, SmoothPullsAVertexTowardItsNeighborsMean) {
    Mesh m = grid();
    m.positions[4].z() = 1.0f;  // a bump in the middle
    const VertexNeighbors n(m);
    EXPECT_EQ(n.offsets[5] - n.offsets[4], 6u);  // the middle vertex: 4 edges of the grid, 2 diagonals
    BrushFootprint f;
    f.vertices = {4};
    f.weights = {1.0f};
    std::vector<Vec3> p = m.positions;
    smooth(f, n, 0.5f, p);
    EXPECT_NEAR(p[4].z(), 0.5f, 1e-6f);  // halfway to the flat neighbors' mean
    smooth(f, n, 1.0f, p);
    EXPECT_NEAR(p[4].z(), 0.0f, 1e-6f);
    EXPECT_EQ(p[0], m.positions[0]);  // outside the footprint
}

}  // namespace
}  // namespace marionette::app
