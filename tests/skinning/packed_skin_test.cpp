// The packed layout: blocks of 16 slots (in mesh order unless the vertices pay to be ordered
// by joint set), as many influence rows as the widest
// vertex of the block, heaviest influence first, padding that weighs nothing.
#include <gtest/gtest.h>

#include "core/skinning/huge_pages.hpp"
#include "core/skinning/kernels/kernel_args.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/random_rig.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"

#include <algorithm>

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
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w, PackedSkin::SlotOrder::MeshOrder);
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
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w, PackedSkin::SlotOrder::MeshOrder);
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
    const PackedSkin p(pos, nor, w);  // one joint set: mesh order
    ASSERT_FALSE(p.permuted());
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
    const PackedSkin p(std::vector<Vec3>(n, Vec3::Zero()), {}, w, PackedSkin::SlotOrder::MeshOrder);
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

// Slots by joint set: a permutation whose slots hold their vertices' weights, positions and
// normals, sorted by joint set within each 4096-vertex window, padding at the end.
TEST(PackedSkin, SlotsByJointSetHoldTheirVertices) {
    const int n = 4096 + 37;  // two sorting windows, a partial last block
    const SkinWeights w = rampWeights(n);
    std::vector<Vec3> pos, nor;
    for (int v = 0; v < n; ++v) {
        pos.emplace_back(float(v), 0.5f * v, -1.0f * v);
        nor.emplace_back(0.0f, 2.0f, 0.0f);
    }
    const PackedSkin p(pos, nor, w, PackedSkin::SlotOrder::ByJointSet);
    ASSERT_TRUE(p.permuted());
    ASSERT_EQ(p.slotCount(), static_cast<std::size_t>(p.blockCount()) * kBlock);
    std::vector<int> seen(n, 0);
    const auto jointSet = [&](int v) {
        std::vector<std::uint32_t> set(w.joints.begin() + w.offsets[v], w.joints.begin() + w.offsets[v + 1]);
        std::sort(set.begin(), set.end());
        return set;
    };
    for (std::size_t s = 0; s < p.slotCount(); ++s) {
        const int v = p.vertexOfSlot(s);
        if (s >= static_cast<std::size_t>(n)) {
            EXPECT_EQ(v, -1) << s;
            continue;
        }
        ASSERT_GE(v, 0);
        ASSERT_LT(v, n);
        ++seen[v];
        EXPECT_EQ(p.slotOfVertex(v), s);
        EXPECT_EQ(v / 4096, static_cast<int>(s / 4096)) << "a vertex stays in its window";
        if (s % 4096 != 0) EXPECT_LE(jointSet(p.vertexOfSlot(s - 1)), jointSet(v)) << s;
        const std::size_t b = s / kBlock, lane = s % kBlock;
        EXPECT_EQ(p.positions()[b * 3 * kBlock + lane], pos[v].x()) << s;
        EXPECT_EQ(p.positions()[b * 3 * kBlock + 2 * kBlock + lane], pos[v].z()) << s;
        EXPECT_EQ(p.normals()[b * 3 * kBlock + kBlock + lane], 1.0f) << s;
        float sum = 0.0f;
        for (std::uint32_t r = p.blockRows()[b]; r < p.blockRows()[b + 1]; ++r) {
            const float weight = p.weights()[r * kBlock + lane];
            if (weight != 0.0f) EXPECT_EQ(weight, w.weight(v, static_cast<std::uint32_t>(p.joints()[r * kBlock + lane]))) << s;
            sum += weight;
        }
        EXPECT_FLOAT_EQ(sum, w.rowSum(v)) << s;
    }
    for (int v = 0; v < n; ++v) EXPECT_EQ(seen[v], 1) << v;
}

TEST(PackedSkin, PackAndUnpackFollowThePermutation) {
    const int n = 333;
    const SkinWeights w = rampWeights(n);
    std::vector<Vec3> pos;
    for (int v = 0; v < n; ++v) pos.emplace_back(float(v), 1.0f + v, 2.0f * v);
    for (const auto order : {PackedSkin::SlotOrder::MeshOrder, PackedSkin::SlotOrder::ByJointSet}) {
        const PackedSkin p(pos, {}, w, order);
        EXPECT_EQ(p.permuted(), order == PackedSkin::SlotOrder::ByJointSet);
        std::vector<float> packed;
        p.packPositions(pos, packed);
        EXPECT_EQ(packed, p.positions()) << "the rest positions pack to the skin's own layout";
        std::vector<Vec3> back;
        p.unpackPositions(packed, back);
        EXPECT_EQ(back, pos);
    }
}

// The order is chosen by estimated cost: Model1's mesh order has blocks of ~16 joints, by joint
// set ~6; a random rig's blocks gain too little to pay for the scattered stores, and a
// tube's neighbouring vertices already share their joints.
TEST(PackedSkin, OnlyCharactersThatGainAreReordered) {
    const RandomRig rig = makeRandomRig(13336, 4, 18, 1);
    EXPECT_FALSE(PackedSkin(rig.positions, rig.normals, rig.weights).permuted());
    TubeRigSpec spec;
    EXPECT_FALSE(packedSkin(*makeTubeRig(spec))->permuted());
    SKIP_WITHOUT_COURSE_DATA();
    EXPECT_TRUE(packedSkin(*loadCourseModel(1))->permuted());
}

// reserveInHugePages (huge_pages.hpp) leaves the vector empty with room for n elements, for
// sizes on either side of a huge page, so the fills that follow never reallocate.
TEST(PackedSkin, ReservesRoomInHugePagesWithoutReallocating) {
    const std::size_t pageFloats = kHugePageBytes / sizeof(float);
    for (const std::size_t n : {std::size_t{1}, pageFloats - 1, 3 * pageFloats + 5}) {
        std::vector<float> v(7, 1.0f);
        reserveInHugePages(v, n);
        EXPECT_TRUE(v.empty()) << n;
        ASSERT_GE(v.capacity(), n) << n;
        const float* before = v.data();
        v.assign(n, 2.0f);
        EXPECT_EQ(v.data(), before) << n;
        EXPECT_EQ(v.front(), 2.0f);
        EXPECT_EQ(v.back(), 2.0f);
    }
}

// A skin whose arrays are big enough to be put in huge pages (200,000 vertices: 2.4 MB of
// rest positions, 3.2 MB each of joints and weights) holds the same rows as the weights say,
// every lane, as the small skins of the tests above: the rows were sized before being filled.
TEST(PackedSkin, BigSkinsHoldTheirRowsToo) {
    const RandomRig rig = makeRandomRig(200000, 4, 18, 3);
    const PackedSkin p(rig.positions, rig.normals, rig.weights, PackedSkin::SlotOrder::MeshOrder);
    ASSERT_GE(p.joints().size() * sizeof(std::int32_t), kHugePageBytes);
    ASSERT_EQ(p.blockRows().back() * kBlock, p.joints().size());
    ASSERT_EQ(p.weights().size(), p.joints().size());
    for (int v = 0; v < p.vertexCount(); v += 97) {
        const std::size_t b = static_cast<std::size_t>(v / kBlock), lane = static_cast<std::size_t>(v % kBlock);
        float sum = 0.0f;
        for (std::uint32_t r = p.blockRows()[b]; r < p.blockRows()[b + 1]; ++r) {
            const float weight = p.weights()[r * kBlock + lane];
            sum += weight;
            EXPECT_EQ(weight, rig.weights.weight(v, static_cast<std::uint32_t>(p.joints()[r * kBlock + lane]))) << v;
        }
        EXPECT_NEAR(sum, 1.0f, 1e-5f) << v;
        EXPECT_EQ(p.positions()[b * 3 * kBlock + lane], rig.positions[static_cast<std::size_t>(v)].x()) << v;
        const Vec3 normal = rig.normals[static_cast<std::size_t>(v)].normalized();
        EXPECT_EQ(p.normals()[b * 3 * kBlock + 2 * kBlock + lane], normal.z()) << v;
    }
}
