// Scenes that the mesh IK tests and benchmarks share: a bendable bar (a tube over a chain of
// three bones, made with the built-in characters' generalized cylinders) at any resolution,
// and example poses of it and of the course models.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/builtin/generalized_cylinder.hpp"
#include "core/builtin/joint_layout.hpp"
#include "core/meshik/example_sources.hpp"
#include "core/meshik/feature_space.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/skinning_method.hpp"

namespace meshik_scenes {

using namespace marionette;

// A bar 3 units tall along +y, radius 0.3, bones base -> j1 -> j2 -> tip one unit each.
// (rings - 1) * sides + 2 vertices.
inline CharacterPtr bar(int rings = 48, int sides = 16) {
    auto c = std::make_shared<Character>();
    c->name = "bar";
    c->skeleton = skeletonFromLayout(
        {{"base", "", {0, 0, 0}}, {"j1", "base", {0, 1, 0}}, {"j2", "j1", {0, 2, 0}}, {"tip", "j2", {0, 3, 0}}},
        "test bar");
    CharacterBuilder b(c->skeleton);
    TubeSpec t;
    t.chain = {0, 1, 2, 3};
    t.radius = profile({{0.0f, 0.0f}, {0.03f, 0.3f}, {0.97f, 0.3f}, {1.0f, 0.0f}});
    t.rings = rings;
    t.sides = sides;
    b.addTube(t);
    c->mesh = std::move(b.mesh());
    c->weights = std::move(b.weights());
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    return c;
}

// The bar's pose with j1 and j2 each bent by `angle` radians about z (and `twist` about y at j1).
inline Pose barPose(const Character& c, float angle, float twist = 0.0f) {
    Pose p = Pose::rest(c.skeleton);
    setJointEuler(c.skeleton, p, 1, Vec3(0, twist, angle));
    setJointEuler(c.skeleton, p, 2, Vec3(0, 0, angle));
    return p;
}

inline float diagonal(const std::vector<Vec3>& positions) {
    const Bounds b = boundsOf(positions);
    return (b.max - b.min).norm();
}

// Model1's legs (hip 5 and 9, knee 6 and 10) and arms (shoulder 13 and 16, elbow 14 and
// 17), see `marionette joints`. `t` from 0 to 1 goes from the rest to a stride with raised arms.
inline Pose model1Pose(const Character& c, float t, float armLift = 1.0f) {
    Pose p = Pose::rest(c.skeleton);
    setJointEuler(c.skeleton, p, 5, Vec3(-0.8f * t, 0, 0));
    setJointEuler(c.skeleton, p, 6, Vec3(0.9f * t, 0, 0));
    setJointEuler(c.skeleton, p, 9, Vec3(0.5f * t, 0, 0));
    setJointEuler(c.skeleton, p, 13, Vec3(0, 0, -0.9f * t * armLift));
    setJointEuler(c.skeleton, p, 14, Vec3(0, -0.8f * t, 0));
    setJointEuler(c.skeleton, p, 16, Vec3(0, 0, 0.9f * t * armLift));
    return p;
}

// Handles spread over the mesh: `count` vertices evenly spaced in index order.
inline std::vector<int> spreadVertices(int vertexCount, int count) {
    std::vector<int> out;
    for (int i = 0; i < count; ++i) out.push_back(static_cast<int>((static_cast<long>(i) * vertexCount) / count));
    return out;
}

inline std::vector<Vec3> at(const std::vector<Vec3>& positions, const std::vector<int>& vertices) {
    std::vector<Vec3> out;
    for (int v : vertices) out.push_back(positions[v]);
    return out;
}

}  // namespace meshik_scenes
