// What the "done when" asks of the methods: the rest mesh at rest, and the classic
// artifacts measured on a closed tube rig (an upper arm, a forearm, a hand): the candy
// wrapper of a 90 degree twist and the bulge of a 90 degree bend.
#include <gtest/gtest.h>

#include "core/metrics/deformation_metrics.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

const char* const kMethods[] = {"lbs", "dqs", "cor", "mush"};

CharacterPtr arm() {
    TubeRigSpec spec;
    spec.joints = 3;
    spec.rings = 61;
    spec.sides = 32;
    return makeTubeRig(spec);
}

// The region volume change of `joint` under `method` with joint 1 (the forearm) turned by
// `degrees` about `axis`.
double regionChange(const Character& c, const char* id, const Vec3& axis, float degrees, int joint) {
    Pose pose = Pose::rest(c.skeleton);
    pose[1].rotation = Quat(Eigen::AngleAxisf(degrees * 3.14159265f / 180.0f, axis));
    AffineList world, m;
    forwardKinematics(c.skeleton, pose, world);
    skinningTransforms(world, c.inverseBinds, m);
    std::vector<Vec3> posed;
    skinCharacter(method(id), c, m, posed);
    for (const RegionVolume& r : metricsBasis(c)->measure(posed).regions)
        if (r.joint == joint) return r.change();
    ADD_FAILURE() << "no region for joint " << joint;
    return 0;
}

void expectRestGivesRest(const Character& c, const std::string& name) {
    AffineList world, m;
    forwardKinematics(c.skeleton, Pose::rest(c.skeleton), world);
    skinningTransforms(world, c.inverseBinds, m);
    for (const char* id : kMethods) {
        std::vector<Vec3> posed, normals;
        skinCharacter(method(id), c, m, posed, &normals);
        double worst = 0;
        for (std::size_t v = 0; v < posed.size(); ++v)
            worst = std::max(worst, double((posed[v] - c.mesh.positions[v]).cwiseAbs().maxCoeff()));
        EXPECT_LE(worst, 1e-6) << name << " " << id;
    }
}

}  // namespace

TEST(Artifacts, EveryMethodGivesTheRestMeshAtRest) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int model = 1; model <= 4; ++model) expectRestGivesRest(*loadCourseModel(model), "Model" + std::to_string(model));
    expectRestGivesRest(*arm(), "tube rig");
}

TEST(Artifacts, CorLosesLessThanAQuarterOfLbsVolumeInATwist) {
    const CharacterPtr c = arm();
    const double lbs = regionChange(*c, "lbs", Vec3::UnitX(), 90, 1);
    const double cor = regionChange(*c, "cor", Vec3::UnitX(), 90, 1);
    ASSERT_LT(lbs, -0.02) << "LBS must show the candy wrapper here";
    EXPECT_LT(std::abs(std::min(cor, 0.0)), 0.25 * std::abs(lbs)) << "lbs " << lbs << ", cor " << cor;
}

TEST(Artifacts, CorBulgesLessThanDqsInABend) {
    // The elbow off the arm's axis, towards the inside of the bend (anatomical joints sit
    // off the limb's axis): DQS turns every vertex about the joint, which swells the bend;
    // CoR turns them about centers on the limb's own axis.
    TubeRigSpec spec;
    spec.rings = 61;
    spec.sides = 32;
    spec.jointOffset = Eigen::Vector2f(0.1f, 0.0f);
    const CharacterPtr c = makeTubeRig(spec);
    for (int joint : {0, 1}) {
        const double dqs = regionChange(*c, "dqs", Vec3::UnitZ(), 90, joint);
        const double cor = regionChange(*c, "cor", Vec3::UnitZ(), 90, joint);
        ASSERT_GT(dqs, 0.02) << "DQS must bulge here, region of joint " << joint;
        EXPECT_LT(cor, dqs) << "region of joint " << joint;
    }
}

TEST(Artifacts, DeltaMushKeepsMoreVolumeThanLbsInATwist) {
    const CharacterPtr c = arm();
    const double lbs = regionChange(*c, "lbs", Vec3::UnitX(), 90, 1);
    const double mush = regionChange(*c, "mush", Vec3::UnitX(), 90, 1);
    EXPECT_GT(mush, lbs);
}
