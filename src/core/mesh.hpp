// A triangle mesh: positions and triangles. Normals are never read from files; they are
// made from the current (skinned) positions whenever they are needed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/math.hpp"

namespace marionette {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;

    int vertexCount() const { return static_cast<int>(positions.size()); }
    int triangleCount() const { return static_cast<int>(triangles.size()); }
};

// One unit normal per triangle, (b - a) x (c - a) normalized; zero for a degenerate triangle.
void faceNormals(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles, std::vector<Vec3>& out);

// One unit normal per vertex: the area-weighted sum of the adjacent face normals.
void vertexNormals(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles, std::vector<Vec3>& out);

// Axis-aligned bounds of the positions; {0,0} for an empty list.
struct Bounds {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
    Vec3 center() const { return 0.5f * (min + max); }
    float radius() const { return 0.5f * (max - min).norm(); }
};
Bounds boundsOf(const std::vector<Vec3>& positions);

}  // namespace marionette
