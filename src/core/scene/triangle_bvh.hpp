// A bounding volume hierarchy over a mesh's triangles for the nearest hit along a ray,
// built once per mesh and refit whenever the vertices move (a skinned pose): the tree's
// shape comes from the rest mesh, its boxes from the current positions, so a pose change
// costs one pass over the triangles, not a rebuild.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette {

struct RayHit {
    int triangle = -1;  // in the mesh's own order
    float t = 0.0f;     // origin + t * direction
    float u = 0.0f, v = 0.0f;  // the point is (1 - u - v) a + u b + v c of the triangle's corners
    bool valid() const { return triangle >= 0; }
};

class TriangleBvh {
public:
    // The tree over `triangles` with boxes from `positions` (leaves of up to 4 triangles,
    // split at the median of the longest axis).
    void build(std::span<const Vec3> positions, std::span<const Triangle> triangles);
    // New positions for the same vertices: every box recomputed bottom up.
    void refit(std::span<const Vec3> positions);
    bool empty() const { return nodes_.empty(); }
    int triangleCount() const { return static_cast<int>(triangles_.size()); }

    // The nearest triangle the ray crosses at t in (0, tMax), either side facing; an invalid
    // hit when there is none. Uses the positions of the last build or refit.
    RayHit intersect(const Vec3& origin, const Vec3& direction, float tMax) const;

private:
    struct Node {
        Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
        std::uint32_t first = 0, count = 0;  // leaf: triangles_[first, first + count)
        std::uint32_t right = 0;             // inner node: its left child is the next node
    };
    std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Vec3>& centroids);
    void boxOfLeaf(Node& node) const;

    std::vector<Node> nodes_;
    std::vector<Triangle> triangles_;     // in leaf order
    std::vector<std::uint32_t> original_;  // each one's index in the mesh
    std::vector<Vec3> positions_;
};

}  // namespace marionette
