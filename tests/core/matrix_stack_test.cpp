#include "core/matrix_stack.hpp"

#include <gtest/gtest.h>

using namespace marionette;

TEST(MatrixStack, EmptyTopIsIdentity) {
    MatrixStack s;
    EXPECT_TRUE(s.top().isIdentity());
    EXPECT_EQ(s.depth(), 0u);
}

TEST(MatrixStack, PushMultipliesOntoTopInOrder) {
    MatrixStack s;
    Affine a = Affine::Identity();
    a.translate(Vec3(1, 2, 3));
    Affine b(Eigen::AngleAxisf(0.5f, Vec3::UnitZ()));
    s.push(a);
    EXPECT_TRUE(s.top().isApprox(a.matrix()));
    s.push(b);
    // top = a * b: b is applied first, as for a child joint inside its parent's frame.
    EXPECT_TRUE(s.top().isApprox((a * b).matrix()));
    EXPECT_FALSE(s.top().isApprox((b * a).matrix()));
    EXPECT_EQ(s.depth(), 2u);
    s.pop();
    EXPECT_TRUE(s.top().isApprox(a.matrix()));
    s.pop();
    EXPECT_TRUE(s.top().isIdentity());
}

TEST(MatrixStack, DeepStackSurvivesReallocation) {
    MatrixStack s;
    Affine step = Affine::Identity();
    step.translate(Vec3(1, 0, 0));
    for (int i = 0; i < 1000; ++i) s.push(step);
    EXPECT_NEAR(s.top()(0, 3), 1000.0f, 1e-3f);
    for (int i = 0; i < 1000; ++i) s.pop();
    EXPECT_TRUE(s.top().isIdentity());
}
