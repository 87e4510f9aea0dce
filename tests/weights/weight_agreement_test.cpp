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
