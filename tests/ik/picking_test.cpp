// Picking in the core: the triangle tree finds the same nearest hit as trying every
// triangle, before and after a refit; the dominant joint is interpolated over the hit
// triangle; the scene picker takes the nearest visible instance, follows pose changes and
// placements; the skeleton pick finds spheres and bones.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/scene/picking.hpp"
#include "ik_test_support.hpp"

namespace marionette {
namespace {

using namespace iktest;

// The nearest hit by trying every triangle (Moller-Trumbore in double).
float bruteForce(const std::vector<Vec3>& p, const std::vector<Triangle>& tris, const Vec3& o, const Vec3& d, int& which) {
    double best = std::numeric_limits<double>::infinity();
    which = -1;
    const Eigen::Vector3d O = o.cast<double>(), D = d.cast<double>();
    for (std::size_t t = 0; t < tris.size(); ++t) {
        const Eigen::Vector3d a = p[tris[t][0]].cast<double>(), e1 = p[tris[t][1]].cast<double>() - a,
                              e2 = p[tris[t][2]].cast<double>() - a;
        const Eigen::Vector3d h = D.cross(e2);
        const double det = e1.dot(h);
        if (std::abs(det) < 1e-30) continue;
        const Eigen::Vector3d s = O - a;
        const double u = s.dot(h) / det;
        if (u < 0 || u > 1) continue;
        const Eigen::Vector3d q = s.cross(e1);
        const double v = D.dot(q) / det;
        if (v < 0 || u + v > 1) continue;
        const double tt = e2.dot(q) / det;
        if (tt > 0 && tt < best) {
            best = tt;
            which = static_cast<int>(t);
        }
    }
    return static_cast<float>(best);
}

void expectSameHitsAsEveryTriangle(const TriangleBvh& bvh, const std::vector<Vec3>& p, const std::vector<Triangle>& tris,
                                   std::mt19937& rng) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const Bounds b = boundsOf(p);
    int hits = 0;
    for (int k = 0; k < 200; ++k) {
        // Aimed at a random point of a random triangle, from a random place around the mesh.
        const Triangle& t = tris[std::uniform_int_distribution<std::size_t>(0, tris.size() - 1)(rng)];
        float x = u(rng), y = u(rng);
        if (x + y > 1) x = 1 - x, y = 1 - y;
        const Vec3 aim = (1 - x - y) * p[t[0]] + x * p[t[1]] + y * p[t[2]];
        const Vec3 from = b.center() + 3.0f * b.radius() * randomTurn(rng, 3.14f).toRotationMatrix().col(0);
        const Vec3 d = aim - from;
        int which = -1;
        const float expected = bruteForce(p, tris, from, d, which);
        const RayHit hit = bvh.intersect(from, d, std::numeric_limits<float>::infinity());
        ASSERT_EQ(hit.valid(), which >= 0) << k;
        if (!hit.valid()) continue;
        ++hits;
        // The same place (float against double: a shared edge, a grazing hit may go either way).
        EXPECT_NEAR(hit.t, expected, 1e-4f) << k;
        const Triangle& h = tris[hit.triangle];
        const Vec3 at = (1 - hit.u - hit.v) * p[h[0]] + hit.u * p[h[1]] + hit.v * p[h[2]];
        EXPECT_LT((at - (from + hit.t * d)).norm(), 1e-4f * b.radius()) << "the barycentrics name the hit point";
    }
    EXPECT_GT(hits, 170);
}

TEST(TriangleBvh, FindsTheNearestHitAsEveryTriangleWouldBeforeAndAfterARefit) {
    SKIP_WITHOUT_COURSE_DATA();
    std::mt19937 rng(4);
    const CharacterPtr c = loadCourseModel(1);
    Instance instance(c);
    TriangleBvh bvh;
    bvh.build(instance.positions(), c->mesh.triangles);
    expectSameHitsAsEveryTriangle(bvh, instance.positions(), c->mesh.triangles, rng);
    // A pose far from the rest: the tree's shape is the rest mesh's, its boxes the pose's.
    for (int j = 0; j < c->skeleton.size(); ++j)
        instance.setJointTransform(j, 0.5f * std::sin(1.3f * j), 0.6f * std::cos(0.7f * j), 0.4f * std::sin(2.1f * j));
    bvh.refit(instance.positions());
    expectSameHitsAsEveryTriangle(bvh, instance.positions(), c->mesh.triangles, rng);
}

// Two triangles side by side, x from 0 to 2, on joints a (left corners) and b (right).
CharacterPtr strip() {
    auto c = std::make_shared<Character>();
    std::vector<Joint> joints(2);
    joints[0].name = "a";
    joints[1].name = "b";
    joints[1].parent = 0;
    joints[1].rest.translation = Vec3(2, 0, 0);
    c->skeleton = Skeleton::fromJoints(joints);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    c->mesh.positions = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
    c->mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    c->weights.addRow({{0u, 1.0f}});
    c->weights.addRow({{0u, 0.2f}, {1u, 0.8f}});
    c->weights.addRow({{0u, 0.2f}, {1u, 0.8f}});
    c->weights.addRow({{0u, 1.0f}});
    validateCharacter(*c, "strip");
    return c;
}

TEST(Picking, TheDominantJointIsInterpolatedOverTheHitTriangle) {
    const CharacterPtr c = strip();
    // Near the left corner joint a leads; near the right ones b (0.8 there).
    EXPECT_EQ(dominantJoint(*c, 0, Vec3(0.9f, 0.05f, 0.05f)), 0);
    EXPECT_EQ(dominantJoint(*c, 0, Vec3(0.05f, 0.9f, 0.05f)), 1);
    // Halfway between a corner of weight (1, 0) and one of (0.2, 0.8): a has 0.6.
    EXPECT_EQ(dominantJoint(*c, 0, Vec3(0.5f, 0.5f, 0.0f)), 0);
    // Where b's blended weight passes a's: 0.8 s > 1 - 0.8 s, s > 0.625.
    EXPECT_EQ(dominantJoint(*c, 0, Vec3(0.3f, 0.7f, 0.0f)), 1);
}

TEST(Picking, TheNearestVisibleInstanceIsPickedThroughItsPlacement) {
    Scene scene;
    scene.instances.emplace_back(strip(), "front");
    scene.instances.emplace_back(strip(), "behind");
    scene.instances[1].placement.position = Vec3(0, 0, -1);
    scene.instances.emplace_back(strip(), "aside");
    scene.instances[2].placement.position = Vec3(5, 0, 0);
    scene.instances[2].placement.rotationDegrees = Vec3(0, 0, 90);  // standing up: x along world y
    ScenePicker picker;
    auto pick = [&](const Vec3& at) { return picker.pickMesh(scene, {at + Vec3(0, 0, 5), Vec3(0, 0, -1)}); };
    std::optional<PickHit> hit = pick(Vec3(0.2f, 0.5f, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->joint, (JointRef{0, 0}));
    EXPECT_NEAR(hit->t, 5.0f, 1e-5f);
    EXPECT_TRUE(hit->point.isApprox(Vec3(0.2f, 0.5f, 0), 1e-5f));
    scene.instances[0].visible = false;
    hit = pick(Vec3(1.9f, 0.5f, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->joint, (JointRef{1, 1}));
    // The turned one: its x runs up the world's y from (5, 0).
    hit = pick(Vec3(4.5f, 1.9f, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->joint, (JointRef{2, 1}));
    EXPECT_FALSE(pick(Vec3(-1, -1, 0)).has_value());
}

TEST(Picking, APoseChangeMovesWhatIsPicked) {
    Scene scene;
    scene.instances.emplace_back(strip());
    ScenePicker picker;
    const Ray ray{Vec3(1.5f, 0.5f, 5), Vec3(0, 0, -1)};
    ASSERT_TRUE(picker.pickMesh(scene, ray).has_value());
    // Turn joint a a quarter turn about y: the strip now stands edge-on, out of the ray's way.
    scene.instances[0].setJointTransform(0, 0, 1.5707964f, 0);
    EXPECT_FALSE(picker.pickMesh(scene, ray).has_value()) << "the tree was refit to the new pose";
    scene.instances[0].resetPose();
    EXPECT_TRUE(picker.pickMesh(scene, ray).has_value());
}

TEST(Picking, SkeletonSpheresPickTheirJointAndBonesTheJointTheyTurnWith) {
    Scene scene;
    scene.instances.emplace_back(strip());
    const ScenePicker picker;
    auto pick = [&](const Vec3& at) { return picker.pickSkeleton(scene, {at + Vec3(0, 0, 5), Vec3(0, 0, -1)}, 0.1f, 0.05f); };
    std::optional<PickHit> hit = pick(Vec3(2.05f, 0, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->joint.joint, 1) << "the sphere at b";
    EXPECT_NEAR(hit->t, 5.0f - std::sqrt(0.01f - 0.0025f), 1e-4f);
    hit = pick(Vec3(1.0f, 0.03f, 0));
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->joint.joint, 0) << "the bone from a to b turns with a";
    EXPECT_FALSE(pick(Vec3(1.0f, 0.2f, 0)).has_value());
}

}  // namespace
}  // namespace marionette
