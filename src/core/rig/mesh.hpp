// A triangle mesh: positions, triangles, optional texture coordinates, and the parts
// (glTF primitives, OBJ material groups) that share a material. Normals are never read
// from files; they are made from the current (skinned) positions whenever they are needed.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace marionette {

using Triangle = std::array<std::uint32_t, 3>;

// A run of triangles drawn with one material.
struct MeshPart {
    std::string name;
    std::uint32_t firstTriangle = 0;
    std::uint32_t triangleCount = 0;
    int material = -1;  // index into Character::materials, -1: the default material
};

struct Mesh {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    // Texture coordinates (v up): empty; or one per vertex, when uvTriangles is empty; or,
    // where a vertex has different coordinates on different faces (a UV seam, as OBJ files
    // and the built-ins' tubes have them), a pool that uvTriangles indexes per corner:
    // triangle t's corners have uvs[uvTriangles[t][0..2]]. uv_seams.hpp splits such a mesh
    // into per-vertex coordinates for the GPU and for glTF.
    std::vector<Vec2> uvs;
    std::vector<Triangle> uvTriangles;
    std::vector<MeshPart> parts;  // empty: the whole mesh is one part with the default material

    int vertexCount() const { return static_cast<int>(positions.size()); }
    int triangleCount() const { return static_cast<int>(triangles.size()); }
    bool hasUvs() const { return !uvs.empty(); }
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
