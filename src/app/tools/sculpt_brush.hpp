// The Sculpt tool's brushes as plain geometry (no GL, no ImGui), so they are tested without
// a window: where the cursor's ray meets the mesh, how much of a stroke a vertex gets, and
// the two brushes.
//
// A brush is a sphere around the point of the surface under the cursor, its radius given in
// screen units and turned into world units at that point's depth: the vertices inside it are
// the ones a stroke moves, so a stroke over an arm leaves the arm's far side alone, unlike a
// screen-space circle. Each gets the stroke scaled by a smooth falloff, 1 at the center and
// 0 at the rim with no crease: (1 - (d/r)^2)^2.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette::app {

// The nearest hit of the ray origin + t * direction with the triangles (t > 0), or nothing.
std::optional<float> rayHitMesh(const Vec3& origin, const Vec3& direction, std::span<const Vec3> positions,
                                std::span<const Triangle> triangles);

float brushFalloff(float distance, float radius);

// The vertices within `radius` of `center`, and each one's falloff.
struct BrushFootprint {
    std::vector<std::uint32_t> vertices;
    std::vector<float> weights;
};
BrushFootprint brushFootprint(std::span<const Vec3> positions, const Vec3& center, float radius);

// Grab: each vertex of the footprint at its start position plus offset * weight * strength.
void grab(const BrushFootprint& footprint, std::span<const Vec3> start, const Vec3& offset, float strength,
          std::span<Vec3> positions);

// Each vertex's neighbors (the vertices it shares an edge with), as offsets into one list.
struct VertexNeighbors {
    std::vector<std::uint32_t> offsets;  // vertexCount + 1
    std::vector<std::uint32_t> neighbors;
    explicit VertexNeighbors(const Mesh& mesh);
};

// Smooth: one Laplacian step, each vertex of the footprint moved toward its neighbors' mean
// by weight * strength (0..1), from the positions before the step (Jacobi, not in place, so
// the order of the vertices does not matter).
void smooth(const BrushFootprint& footprint, const VertexNeighbors& neighbors, float strength,
            std::span<Vec3> positions);

}  // namespace marionette::app
