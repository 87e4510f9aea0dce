// The four course characters load and skin.
#include <gtest/gtest.h>

#include "core/io/asset_spec.hpp"
#include "core/io/pose_file.hpp"
#include "core/scene/instance.hpp"
#include "test_support.hpp"

using namespace marionette;

class CourseModel : public ::testing::TestWithParam<int> {};

TEST_P(CourseModel, LoadsAndSkins) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = loadCourseModel(GetParam());
    EXPECT_EQ(c->skeleton.size(), 18);
    EXPECT_EQ(c->mesh.vertexCount(), 13336);
    EXPECT_EQ(c->mesh.triangleCount(), 26668);
    EXPECT_LE(c->weights.maxInfluences(), 17);
    for (int v = 0; v < c->weights.vertexCount(); ++v) ASSERT_NEAR(c->weights.rowSum(v), 1.0f, 1e-5f);
    EXPECT_TRUE(c->warnings.empty());

    Instance posed(c);
    for (int j = 0; j < c->skeleton.size(); ++j) posed.setJointTransform(j, 0.1f, 0.2f, 0.3f);
    const Bounds bind = boundsOf(c->mesh.positions);
    const Bounds posedBounds = boundsOf(posed.positions());
    // Still a character of about the same size, somewhere near where it was.
    EXPECT_NEAR(posedBounds.radius(), bind.radius(), 0.5f * bind.radius());
    EXPECT_LT((posedBounds.center() - bind.center()).norm(), bind.radius());
}

TEST_P(CourseModel, RawWeightsKeepTheFileSums) {
    SKIP_WITHOUT_COURSE_DATA();
    AssetSpec src = AssetSpec::fromArgument(courseModel(GetParam()));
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

TEST(CourseFormat, AnyOfTheThreeFileNamesOpensTheCharacter) {
    SKIP_WITHOUT_COURSE_DATA();
    for (const char* ext : {"", ".skel", ".obj", ".attach"}) {
        const Asset a = loadAsset(AssetSpec::fromArgument(courseModel(1) + ext));
        EXPECT_EQ(a.format, "course") << ext;
        ASSERT_EQ(a.characters.size(), 1u) << ext;
        EXPECT_EQ(a.characters[0]->mesh.vertexCount(), 13336) << ext;
        EXPECT_EQ(a.characters[0]->sources.weights, courseModel(1) + ".attach") << ext;
    }
    EXPECT_EQ(loadAsset(AssetSpec::fromArgument("humanoid")).format, "builtin");
    EXPECT_THROW(loadCharacter(AssetSpec::fromArgument("/no/such/model")), std::invalid_argument);
}

TEST(CourseFormat, ASkeletonAloneIsACharacterWithoutAMesh) {
    SKIP_WITHOUT_COURSE_DATA();
    AssetSpec spec;
    spec.skel = courseModel(2) + ".skel";
    const CharacterPtr c = loadCharacter(spec);
    EXPECT_EQ(c->skeleton.size(), 18);
    EXPECT_FALSE(c->hasMesh());
    EXPECT_EQ(c->inverseBinds.size(), 18u);
}

TEST(CourseFormat, InverseBindsAreTheRestPosesInverses) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = loadCourseModel(3);
    for (int j = 0; j < c->skeleton.size(); ++j)
        EXPECT_TRUE((c->inverseBinds[j] * c->skeleton.restWorld(j)).matrix().isIdentity(1e-6f)) << j;
}
