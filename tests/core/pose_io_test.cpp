#include "core/io/pose_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/skel_reader.hpp"
#include "test_util.hpp"

using namespace marionette;

TEST(PoseIo, ReadsEulerAnglesWithCommentsAndShortFiles) {
    const Pose p = parsePose("# a pose\n0 0 0\n\n0.5 0 -0.25  # elbow\n", "a.pose", 4);
    ASSERT_EQ(p.size(), 4);
    EXPECT_TRUE(p.euler(1).isApprox(Vec3(0.5f, 0, -0.25f), 1e-6f));
    EXPECT_TRUE(p.rotations[2].isApprox(Quat::Identity()));  // missing lines stay at zero
    EXPECT_TRUE(p.rotations[3].isApprox(Quat::Identity()));
}

TEST(PoseIo, BadInput) {
    expectInputError([] { parsePose("0 0 0\n0 0 0\n0 0 0\n", "a.pose", 2); }, 3, "more pose lines");
    expectInputError([] { parsePose("0 0\n", "a.pose", 2); }, 1, "expected 'rx ry rz'");
    expectInputError([] { parsePose("0 0 q\n", "a.pose", 2); }, 1, "not a number");
    expectInputError([] { parsePose("0 0 nan\n", "a.pose", 2); }, 1, "not finite");
}

TEST(PoseIo, WriteThenReadRoundTrips) {
    const Skeleton s = parseSkel("0 0 0 -1 hips\n0 1 0 0 knee\n", "a.skel");
    Pose p = Pose::identity(2);
    p.setEuler(1, Vec3(0.3f, -0.2f, 1.0f));
    const auto path = (std::filesystem::temp_directory_path() / "marionette_rt.pose").string();
    writePose(path, p, s);
    const Pose back = readPose(path, 2);
    EXPECT_TRUE(back.rotations[1].isApprox(p.rotations[1], 1e-6f));
    std::filesystem::remove(path);
}
