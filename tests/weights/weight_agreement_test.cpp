#include "core/weights/weight_agreement.hpp"

#include <gtest/gtest.h>

using namespace marionette;

TEST(WeightAgreement, CountsDominantJointsAndRowDistance) {
    SkinWeights a, b;
    a.addRow({{1, 0.7f}, {2, 0.3f}});
    b.addRow({{1, 0.6f}, {2, 0.4f}});  // same dominant joint, distance 0.1
    a.addRow({{1, 1.0f}});
    b.addRow({{3, 1.0f}});  // disjoint: distance 1
    const WeightAgreement r = compareWeights(a, b);
    EXPECT_FLOAT_EQ(r.dominantJointAgreement, 0.5f);
    EXPECT_NEAR(r.meanRowDistance, (0.1f + 1.0f) / 2.0f, 1e-6f);
    const WeightAgreement same = compareWeights(a, a);
    EXPECT_FLOAT_EQ(same.dominantJointAgreement, 1.0f);
    EXPECT_FLOAT_EQ(same.meanRowDistance, 0.0f);
}

TEST(WeightAgreement, DominantJointPrefersTheLargestWeight) {
    SkinWeights w;
    w.addRow({{1, 0.2f}, {4, 0.5f}, {6, 0.3f}});
    w.addRow({});
    EXPECT_EQ(dominantJoint(w, 0), 4);
    EXPECT_EQ(dominantJoint(w, 1), -1);
}

// A row whose top weight is shared by several joints agrees with any of them: the measure
// must not depend on how the joints are numbered (a real rig with 134 tied rows moved from
// 79.5% to 78.2% when its joints were shuffled, while the top joint broke ties by index).
TEST(WeightAgreement, ATieAgreesWithEachOfTheTiedJoints) {
    SkinWeights a, b;
    a.addRow({{1, 0.5f}, {2, 0.5f}});
    b.addRow({{2, 1.0f}});  // the second of the tied joints
    a.addRow({{1, 0.4f}, {2, 0.4f}, {3, 0.2f}});
    b.addRow({{1, 0.3f}, {3, 0.7f}});  // a joint that is not among the tied ones
    a.addRow({{4, 0.5f}, {5, 0.5f}});
    b.addRow({{5, 0.5f}, {6, 0.5f}});  // ties on both sides that share joint 5
    const WeightAgreement r = compareWeights(a, b);
    EXPECT_FLOAT_EQ(r.dominantJointAgreement, 2.0f / 3.0f);
    EXPECT_FLOAT_EQ(compareWeights(b, a).dominantJointAgreement, 2.0f / 3.0f);
}

TEST(WeightAgreement, DoesNotDependOnJointOrder) {
    // Rows with ties and without, then the same rows with the joints numbered backwards.
    SkinWeights a, b, aShuffled, bShuffled;
    const auto flip = [](std::uint32_t j) { return 9 - j; };
    for (int v = 0; v < 40; ++v) {
        // a: joints j and j + 1, tied on odd rows; b: its top joint is j + 1 on odd rows (the
        // higher index of the tie), some other joint on even ones.
        const std::uint32_t j = 1 + v % 7, k = v % 2 ? j + 1 : 1 + (v * 3) % 8;
        const std::vector<std::pair<std::uint32_t, float>> ra{{j, 0.5f}, {j + 1, v % 2 ? 0.5f : 0.3f}};
        const std::vector<std::pair<std::uint32_t, float>> rb{{k, 0.6f}, {k == j ? j + 1 : j, 0.4f}};
        a.addRow(ra), b.addRow(rb);
        std::vector<std::pair<std::uint32_t, float>> sa, sb;
        for (auto [joint, w] : ra) sa.emplace_back(flip(joint), w);
        for (auto [joint, w] : rb) sb.emplace_back(flip(joint), w);
        aShuffled.addRow(sa), bShuffled.addRow(sb);
    }
    EXPECT_FLOAT_EQ(compareWeights(a, b).dominantJointAgreement, compareWeights(aShuffled, bShuffled).dominantJointAgreement);
}
