// A mesh's connected parts and which of them are closed, for volumes.
//
// Parts are found over welded vertices (coincident ones, as at UV seams, count as one), so
// a seam neither splits a part nor opens it. A part is closed when every edge of it is
// shared by exactly two of its triangles, in opposite directions (a consistently oriented
// watertight surface): only then is its signed volume, sum of a . (b x c) / 6 over its
// triangles, the volume it encloses.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette {

struct MeshParts {
    std::vector<std::uint32_t> welded;  // vertex -> welded vertex (coincident vertices share one)
    std::vector<int> partOfTriangle;    // one per triangle
    std::vector<std::uint8_t> closed; // one per part
    int partCount() const { return static_cast<int>(closed.size()); }
    int closedCount() const;
    bool allClosed() const { return closedCount() == partCount(); }
};

MeshParts findMeshParts(const Mesh& mesh);

// Signed volume of the closed parts (sum of a . (b x c) / 6 over their triangles, in
// `positions`, which need not be the mesh's own). Positive for outward-facing triangles.
double closedVolume(std::span<const Vec3> positions, const std::vector<Triangle>& triangles, const MeshParts& parts);

}  // namespace marionette
