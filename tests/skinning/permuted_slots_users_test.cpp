// Code outside the kernels that lays data out by packed slot must follow the slot order when
// the packing reorders the vertices by joint set (PackedSkin::SlotOrder): pose-space
// corrections on Model1, which the packing reorders, reproduce their example through the
// Vec3 path and through the packed one.
#include <gtest/gtest.h>

#include "core/pose/forward_kinematics.hpp"
#include "core/rig/mesh.hpp"
#include "core/psd/pose_space_deformer.hpp"
#include "core/skinning/packed_skin.hpp"
#include "core/skinning/skinning_method.hpp"
#include "test_support.hpp"

using namespace marionette;

TEST(PermutedSlots, PoseSpaceCorrectionsFollowTheSlots) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = loadCourseModel(1);
    ASSERT_TRUE(packedSkin(*c)->permuted()) << "Model1 must be reordered for this test to mean anything";
    Pose pose = Pose::rest(c->skeleton);
    for (int j = 1; j < c->skeleton.size(); ++j) setJointEuler(c->skeleton, pose, j, Vec3(0.2f, -0.1f, 0.3f));
    AffineList world, t;
    forwardKinematics(c->skeleton, pose, world);
    skinningTransforms(world, c->inverseBinds, t);
    const SkinningMethod& lbs = method("lbs");
    const std::size_t n = c->mesh.positions.size();
    std::vector<Vec3> target(n);
    lbs.skin({*c, t, {}}, {target, {}}, {});
    // A sculpt of the first third of the mesh (in mesh order), each vertex moved its own way.
    for (std::size_t v = 0; v < n / 3; ++v) target[v] += 0.002f * Vec3(float(v % 7), float(v % 5), float(v % 3));
    const PoseSpaceDeformer psd(c, {{pose, target, "sculpt", 1}});
    const double tolerance = 1e-4 * 2.0 * boundsOf(c->mesh.positions).radius();

    std::vector<Vec3> rest, viaVec3(n), viaPacked(n);
    psd.correctedRest(lbs, pose, rest);
    lbs.skin({*c, t, rest}, {viaVec3, {}}, {});
    PackedCorrectedRest packed;
    psd.correctedRestPacked(lbs, pose, packed);
    lbs.skin({*c, t, {}, packed.positions}, {viaPacked, {}}, {});
    double vec3Error = 0, packedError = 0;
    for (std::size_t v = 0; v < n; ++v) {
        vec3Error = std::max(vec3Error, double((viaVec3[v] - target[v]).norm()));
        packedError = std::max(packedError, double((viaPacked[v] - target[v]).norm()));
    }
    EXPECT_LE(vec3Error, tolerance);
    EXPECT_LE(packedError, tolerance);
}
