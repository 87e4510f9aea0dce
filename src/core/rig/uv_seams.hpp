// Per-vertex texture coordinates for a mesh whose UVs are per corner (Mesh::uvTriangles):
// a vertex on a UV seam becomes one copy per distinct coordinate. The GPU and glTF need
// one coordinate per vertex; skinning, weights and every file Marionette writes in its own
// vertex order keep the mesh as it is, so only the renderer and the glTF writer split.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette {

struct SplitMesh {
    // The mesh vertex each split vertex copies. The first vertexCount() entries are the
    // mesh's own vertices in order (so split vertex v < vertexCount() is mesh vertex v);
    // the copies on seams follow.
    std::vector<std::uint32_t> vertex;
    std::vector<Vec2> uvs;            // one per split vertex (empty when the mesh has none)
    std::vector<Triangle> triangles;  // indexing split vertices
    bool identity() const { return triangles.empty(); }  // nothing was split: use the mesh as it is
};

// Empty (identity) when the mesh's uvs are already per vertex or absent.
SplitMesh splitAtUvSeams(const Mesh& mesh);

}  // namespace marionette
