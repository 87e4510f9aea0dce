// The packed layout: blocks of 16 in mesh order, as many influence rows as the widest
// vertex of the block, heaviest influence first, padding that weighs nothing.
#include <gtest/gtest.h>

#include "core/skinning/kernels/kernel_args.hpp"
#include "core/skinning/packed_skin.hpp"

using namespace marionette;
using skinning_detail::kBlock;

namespace {

// Vertex v has v % 5 + 1 influences; joint k of it weighs k + 1 (so the heaviest is last in CSR).
SkinWeights rampWeights(int vertices) {
    SkinWeights w;
    for (int v = 0; v < vertices; ++v) {
        std::vector<std::pair<std::uint32_t, float>> row;
        for (int k = 0; k <= v % 5; ++k) row.emplace_back(static_cast<std::uint32_t>(k + v % 3), float(k + 1));
        w.addRow(row);
    }
    return w;
}

}  // namespace

TEST(PackedSkin, BlocksHaveTheirWidestVertexsRowCount) {
    const int n = 37;  // two full blocks and a partial one
    const SkinWeights w = rampWeights(n);
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w);
    ASSERT_EQ(p.blockCount(), 3);
    for (int b = 0; b < p.blockCount(); ++b) {
        int widest = 0;
        for (int v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) widest = std::max(widest, w.influenceCount(v));
        EXPECT_EQ(p.blockRows()[b + 1] - p.blockRows()[b], static_cast<std::uint32_t>(widest)) << b;
    }
    EXPECT_EQ(p.requiredJoints(), 2 + 4 + 1);  // highest joint used: 4 + 2, plus one
}

TEST(PackedSkin, InfluencesAreHeaviestFirstAndPaddingWeighsNothing) {
    const int n = 20;
    const SkinWeights w = rampWeights(n);
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w);
    for (int v = 0; v < n; ++v) {
        const int b = v / kBlock, lane = v % kBlock;
        const int rows = static_cast<int>(p.blockRows()[b + 1] - p.blockRows()[b]);
        float previous = 1e30f, sum = 0.0f;
        for (int r = 0; r < rows; ++r) {
            const std::size_t at = (p.blockRows()[b] + r) * kBlock + lane;
            const float weight = p.weights()[at];
            EXPECT_LE(weight, previous) << v;
            previous = weight;
            sum += weight;
            if (r < w.influenceCount(v))
                EXPECT_EQ(weight, w.weight(v, static_cast<std::uint32_t>(p.joints()[at]))) << v;
            else
                EXPECT_EQ(weight, 0.0f) << v;
        }
        EXPECT_FLOAT_EQ(sum, w.rowSum(v)) << v;
    }
}

TEST(PackedSkin, PositionsAndNormalsAreStoredByBlockRows) {
    std::vector<Vec3> pos, nor;
    SkinWeights w;
    for (int v = 0; v < 18; ++v) {
        pos.emplace_back(float(v), 100.0f + v, 200.0f + v);
        nor.emplace_back(0.0f, 0.0f, 3.0f);  // normalized when packed
        w.addRow({{0, 1.0f}});
    }
    const PackedSkin p(pos, nor, w);
    ASSERT_TRUE(p.hasNormals());
    EXPECT_EQ(p.positions()[3 * kBlock + 1], 17.0f);           // block 1, x row, lane 1
    EXPECT_EQ(p.positions()[3 * kBlock + kBlock + 1], 117.0f);  // its y
    EXPECT_EQ(p.positions()[2 * kBlock + 5], 205.0f);          // block 0, z row, lane 5
    EXPECT_EQ(p.normals()[2 * kBlock + 5], 1.0f);
}

TEST(PackedSkin, RejectsMismatchedSizes) {
    const SkinWeights w = rampWeights(4);
    EXPECT_THROW(PackedSkin(std::vector<Vec3>(3), {}, w), std::invalid_argument);
    EXPECT_THROW(PackedSkin(std::vector<Vec3>(4), std::vector<Vec3>(2), w), std::invalid_argument);
}

// The dense palette LBS reads instead of the rows: each block's distinct joints, and per
// joint the 16 lanes' weights, which must give every vertex exactly its own weights.
TEST(PackedSkin, PalettesHoldEachVertexsWeights) {
    const int n = 37;
    const SkinWeights w = rampWeights(n);  // 7 distinct joints a block, up to 5 rows: palettes
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w);
    ASSERT_EQ(p.paletteRows().size(), static_cast<std::size_t>(p.blockCount() + 1));
    EXPECT_EQ(p.paletteBlockCount(), p.blockCount());
    for (int b = 0; b < p.blockCount(); ++b) {
        const std::uint32_t e0 = p.paletteRows()[b], e1 = p.paletteRows()[b + 1];
        for (std::uint32_t e = e0; e + 1 < e1; ++e) EXPECT_LT(p.paletteJoints()[e], p.paletteJoints()[e + 1]) << b;
        for (int v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) {
            float sum = 0.0f;
            for (std::uint32_t e = e0; e < e1; ++e) {
                const float weight = p.paletteWeights()[e * kBlock + v % kBlock];
                EXPECT_EQ(weight, w.weight(v, static_cast<std::uint32_t>(p.paletteJoints()[e]))) << v;
                sum += weight;
            }
            EXPECT_FLOAT_EQ(sum, w.rowSum(v)) << v;
        }
    }
}

TEST(PackedSkin, BlocksTouchingManyJointsKeepTheirRows) {
    // One influence a vertex, a different joint for each: 16 distinct joints against 1 row.
    SkinWeights w;
    for (int v = 0; v < 32; ++v) w.addRow({{static_cast<std::uint32_t>(v), 1.0f}});
    const PackedSkin p(std::vector<Vec3>(32, Vec3::Zero()), {}, w);
    EXPECT_EQ(p.paletteBlockCount(), 0);
    EXPECT_TRUE(p.paletteJoints().empty());
}
