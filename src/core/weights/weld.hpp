// Welding: real meshes split vertices along seams (UV or normal seams), which cuts the
// surface into pieces that heat cannot cross. Welding merges vertices closer than a tolerance
// so the Laplacian sees one connected surface; weights computed on the welded vertex are
// copied back to every original vertex, so duplicates never tear apart when posed.
#pragma once

#include <cstdint>
#include <vector>

#include "core/math.hpp"

namespace marionette {

struct Welding {
    std::vector<std::uint32_t> welded;  // original vertex -> welded vertex
    std::vector<Vec3> positions;        // one per welded vertex (the first original's)
    int duplicates() const { return static_cast<int>(welded.size() - positions.size()); }
};

// Merges vertices within `tolerance` of an earlier kept vertex (a uniform grid, so the cost
// is linear in the vertex count).
Welding weldVertices(const std::vector<Vec3>& positions, float tolerance);

}  // namespace marionette
