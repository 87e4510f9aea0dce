// Instance skins with the fast kernels and the method it is set to.
#include <gtest/gtest.h>

#include "core/io/asset_spec.hpp"
#include "core/scene/instance.hpp"
#include "double_reference.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

CharacterPtr model3() { return loadCourseModel(3); }

void pose(Instance& p) {
    p.setJointTransform(2, 0.5f, 0.2f, -0.9f);
    p.setJointTransform(5, -1.2f, 0.4f, 0.3f);
    p.setJointTransform(13, 0.0f, 1.4f, 0.6f);
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Eigen::Vector3d>& b) {
    double m = 0.0;
    for (std::size_t v = 0; v < b.size(); ++v) m = std::max(m, (a[v].cast<double>() - b[v]).norm());
    return m;
}

}  // namespace

TEST(InstanceSkinning, HonorsTheSkinningMethod) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = model3();
    Instance posed(c);
    pose(posed);
    std::vector<Vec3> normals;
    vertexNormals(c->mesh.positions, c->mesh.triangles, normals);
    const auto lbs = reference::linearBlendDouble(c->mesh.positions, normals, c->weights, posed.skinTransforms());
    const auto dqs = reference::dualQuaternionDouble(c->mesh.positions, normals, c->weights, posed.skinTransforms());
    ASSERT_GT(maxDistance(posed.positions(), dqs.positions), 1e-3) << "the pose must tell the methods apart";

    EXPECT_LE(maxDistance(posed.positions(), lbs.positions), 1e-5);
    EXPECT_LE(maxDistance(posed.vertexNormals(), lbs.normals), 1e-4);
    posed.method = &method("dqs");
    EXPECT_LE(maxDistance(posed.positions(), dqs.positions), 1e-5);
    EXPECT_LE(maxDistance(posed.vertexNormals(), dqs.normals), 1e-5);
    posed.method = &method("lbs");
    EXPECT_LE(maxDistance(posed.positions(), lbs.positions), 1e-5);
}

TEST(InstanceSkinning, VertexNormalsFollowThePose) {
    SKIP_WITHOUT_COURSE_DATA();
    Instance posed(model3());
    const std::vector<Vec3> bindNormals = posed.vertexNormals();
    posed.setJointTransform(0, 0.0f, 3.14159265f, 0.0f);  // the whole body turns half round y
    const auto& turned = posed.vertexNormals();
    ASSERT_EQ(turned.size(), bindNormals.size());
    for (std::size_t v = 0; v < turned.size(); v += 97) {
        const Vec3 want(-bindNormals[v].x(), bindNormals[v].y(), -bindNormals[v].z());
        ASSERT_TRUE(turned[v].isApprox(want, 1e-4f) || want.isZero()) << v;
        ASSERT_NEAR(turned[v].norm(), want.isZero() ? 0.0f : 1.0f, 1e-5f) << v;
    }
}
