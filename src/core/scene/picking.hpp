// Picking: which instance and joint lie under a ray, on the posed, skinned mesh or on the
// skeleton's joint spheres and bones. Rays are in world space (an instance's placement is
// undone per instance); the renderer's camera makes them from pixels.
//
// A mesh hit names the joint the hit point follows most: each joint's weight interpolated
// over the hit triangle at the point, the largest one. The skinned positions are the ones
// the instance draws with (its method, or a split pane's override), from the CPU kernels;
// with GPU skinning the shader's positions agree with them within 1e-4, so a pick stays on
// the triangle drawn under the cursor.
//
// A ScenePicker keeps one triangle tree per instance, built once per character and refit
// when the instance's pose (or method) changes; a pick on an unchanged pose only walks the trees.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/scene/triangle_bvh.hpp"

namespace marionette {

struct Ray {
    Vec3 origin = Vec3::Zero();
    Vec3 direction = Vec3::UnitZ();  // need not be unit; distances are in its lengths
};

struct PickHit {
    JointRef joint;                     // instance and joint
    Vec3 point = Vec3::Zero();          // world
    float t = 0.0f;                     // along the ray
    int triangle = -1;                  // mesh hits: the triangle, -1 for the skeleton
    Vec3 barycentric = Vec3::Zero();    // mesh hits: the corners' shares
};

// How big the skeleton view draws an instance's joints and bones (its sphere radius and its
// bones' half width).
struct SkeletonPickSizes {
    float jointRadius = 0.025f;
    float boneRadius = 0.025f;
};

// The joint with the largest weight at `barycentric` in triangle `triangle` of the
// character's mesh (each corner's weights blended by its share); -1 for a weightless triangle.
int dominantJoint(const Character& character, int triangle, const Vec3& barycentric);

class ScenePicker {
public:
    // The nearest mesh surface of a visible instance along the ray. `methodOverride`: the
    // skinning method the view draws every instance with (nullptr: each instance's own).
    std::optional<PickHit> pickMesh(const Scene& scene, const Ray& ray, const SkinningMethod* methodOverride = nullptr);
    // The nearest joint sphere or bone of a visible instance's skeleton. A bone, from a
    // joint to its child, picks the joint it turns with (the parent); a sphere its joint.
    // Sizes as the skeleton view draws each instance (bones as capsules of its half width).
    std::optional<PickHit> pickSkeleton(const Scene& scene, const Ray& ray,
                                        const std::function<SkeletonPickSizes(const Instance&)>& sizes) const;
    // The same sizes for every instance.
    std::optional<PickHit> pickSkeleton(const Scene& scene, const Ray& ray, float jointRadius, float boneRadius) const {
        return pickSkeleton(scene, ray, [=](const Instance&) { return SkeletonPickSizes{jointRadius, boneRadius}; });
    }

private:
    struct Tree {
        const Character* character = nullptr;
        std::uint64_t revision = 0;
        const SkinningMethod* method = nullptr;
        TriangleBvh bvh;
    };
    std::vector<Tree> trees_;  // by instance index
};

}  // namespace marionette
