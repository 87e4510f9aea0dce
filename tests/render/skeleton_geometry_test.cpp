#include "render/skeleton_geometry.hpp"

#include <gtest/gtest.h>

#include "core/io/asset_spec.hpp"
#include "test_support.hpp"

namespace marionette::render {
namespace {

// The unit cube's corners after the box transform.
std::vector<Vec3> boxCorners(const Affine& box) {
    std::vector<Vec3> out;
    for (float x : {-0.5f, 0.5f})
        for (float y : {-0.5f, 0.5f})
            for (float z : {-0.5f, 0.5f}) out.push_back(box * Vec3(x, y, z));
    return out;
}

TEST(BoneBox, SpansTheBoneWithTheAssignmentsFrame) {
    const Vec3 offset(0.3f, -0.4f, 1.2f);
    const float r = 0.025f, length = offset.norm();
    const Affine box = boneBoxTransform(offset, r);
    const Vec3 z = offset.normalized();
    const Vec3 y = z.cross(Vec3::UnitZ()).normalized();
    const Vec3 x = y.cross(z).normalized();
    // In the bone's frame (x, y, z) every corner is at (+-r, +-r, 0 or L).
    for (const Vec3& corner : boxCorners(box)) {
        EXPECT_NEAR(std::abs(corner.dot(x)), r, 1e-6f);
        EXPECT_NEAR(std::abs(corner.dot(y)), r, 1e-6f);
        const float along = corner.dot(z);
        EXPECT_TRUE(std::abs(along) < 1e-6f || std::abs(along - length) < 1e-5f) << along;
    }
    // The box's own axes are the assignment's x, y, z (not just some frame around the bone).
    EXPECT_TRUE(box.linear().col(0).normalized().isApprox(x, 1e-5f));
    EXPECT_TRUE(box.linear().col(1).normalized().isApprox(y, 1e-5f));
    EXPECT_TRUE((box * Vec3(0, 0, 0.5f)).isApprox(offset, 1e-5f));
    EXPECT_TRUE((box * Vec3(0, 0, -0.5f)).isZero(1e-6f));
}

TEST(BoneBox, BoneAlongZUsesAnotherHelperAxis) {
    for (float sign : {1.0f, -1.0f}) {
        const Vec3 offset(0, 0, 0.5f * sign);
        const Affine box = boneBoxTransform(offset, 0.1f);
        EXPECT_TRUE(box.matrix().allFinite());
        EXPECT_NEAR(box.linear().col(0).norm(), 0.2f, 1e-6f);
        EXPECT_NEAR(box.linear().col(1).norm(), 0.2f, 1e-6f);
        EXPECT_TRUE((box * Vec3(0, 0, 0.5f)).isApprox(offset, 1e-6f));
        EXPECT_NEAR(box.linear().col(0).dot(box.linear().col(1)), 0.0f, 1e-6f);
    }
}

TEST(SkeletonSizes, AssignmentSizesOnTheCourseModels) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int n = 1; n <= 4; ++n) {
        const std::string prefix = courseModel(n);
        const CharacterPtr c = loadCharacter(AssetSpec::fromArgument(prefix));
        const SkeletonSizes sizes = skeletonSizes(c->skeleton);
        EXPECT_FLOAT_EQ(sizes.jointRadius, 0.025f) << prefix;
        EXPECT_FLOAT_EQ(sizes.boneHalfWidth, 0.025f) << prefix;
    }
}

TEST(SkeletonSizes, ScaleWithTheCharacter) {
    auto chain = [](float length) {
        std::vector<Joint> joints(2);
        joints[1].parent = 0;
        joints[1].rest.translation = Vec3(0, length, 0);
        return Skeleton::fromJoints(joints);
    };
    EXPECT_FLOAT_EQ(skeletonSizes(chain(100.0f)).jointRadius, 0.025f * 40.0f);
    EXPECT_FLOAT_EQ(skeletonSizes(chain(0.05f)).boneHalfWidth, 0.025f * 0.2f);
    EXPECT_FLOAT_EQ(skeletonSizes(chain(1.0f)).jointRadius, 0.025f);
}

}  // namespace
}  // namespace marionette::render
