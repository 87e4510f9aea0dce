// The four course characters load and skin.
#include <gtest/gtest.h>

#include "core/io/model_loader.hpp"
#include "core/io/pose_io.hpp"
#include "core/posed_character.hpp"
#include "test_util.hpp"

using namespace marionette;

class CourseModel : public ::testing::TestWithParam<int> {};

TEST_P(CourseModel, LoadsAndSkins) {
    ModelSource src = ModelSource::fromArgument(courseModel(GetParam()));
    const CharacterPtr c = loadCharacter(src);
    EXPECT_EQ(c->skeleton.size(), 18);
    EXPECT_EQ(c->mesh.vertexCount(), 13336);
    EXPECT_EQ(c->mesh.triangleCount(), 26668);
    EXPECT_LE(c->weights.maxInfluences(), 17);
    for (int v = 0; v < c->weights.vertexCount(); ++v) ASSERT_NEAR(c->weights.rowSum(v), 1.0f, 1e-5f);
    EXPECT_TRUE(c->warnings.empty());

    PosedCharacter posed(c);
    for (int j = 0; j < c->skeleton.size(); ++j) posed.setJointTransform(j, 0.1f, 0.2f, 0.3f);
    const Bounds bind = boundsOf(c->mesh.positions);
    const Bounds posedBounds = boundsOf(posed.positions());
    // Still a character of about the same size, somewhere near where it was.
    EXPECT_NEAR(posedBounds.radius(), bind.radius(), 0.5f * bind.radius());
    EXPECT_LT((posedBounds.center() - bind.center()).norm(), bind.radius());
}

TEST_P(CourseModel, RawWeightsKeepTheFileSums) {
    ModelSource src = ModelSource::fromArgument(courseModel(GetParam()));
    src.rawWeights = true;
    const CharacterPtr c = loadCharacter(src);
    float lo = 2, hi = 0;
    for (int v = 0; v < c->weights.vertexCount(); ++v) {
        lo = std::min(lo, c->weights.rowSum(v));
        hi = std::max(hi, c->weights.rowSum(v));
    }
    EXPECT_GT(lo, 0.999f);
    EXPECT_LT(hi, 1.001f);
    EXPECT_FALSE(lo == 1.0f && hi == 1.0f);  // the file's rows are not exactly 1
}

INSTANTIATE_TEST_SUITE_P(Course, CourseModel, ::testing::Values(1, 2, 3, 4));

TEST(ModelSource, PrefixWithExtensionAndBuiltins) {
    EXPECT_EQ(ModelSource::fromArgument(courseModel(1) + ".skel").prefix, courseModel(1));
    EXPECT_EQ(ModelSource::fromArgument("humanoid").builtin, "humanoid");
    EXPECT_THROW(loadCharacter(ModelSource::fromArgument("/no/such/model")), std::invalid_argument);
}
