// Which vertices mesh IK may move, and which triangles speak in its energy.
//
// Pinned vertices are of three kinds:
//   - handles, which the user drags: the solve puts them at their targets;
//   - frozen vertices (a region the user froze, as in the paper's lion figure): they stay
//     where they are, and the triangles with all three corners frozen leave the energy, so
//     the frozen region neither moves nor pulls the blending weights towards its shape;
//   - anchors: one vertex of every connected piece of the mesh that has no handle and no
//     frozen vertex (the energy only sees gradients, so such a piece could float anywhere),
//     and every vertex that no kept triangle uses. They stay where they are.
// The others are the unknowns of the sparse solve, numbered in vertex order.
#pragma once

#include <span>
#include <vector>

#include "core/meshik/gradient_operator.hpp"

namespace marionette::meshik {

enum class VertexRole : unsigned char { Free, Handle, Frozen, Anchor };

struct ConstraintRegions {
    std::vector<VertexRole> role;  // one per vertex
    std::vector<int> unknown;      // one per vertex: its index among the unknowns, -1 when pinned
    int unknownCount = 0;
    std::vector<double> frameWeights;  // one per frame of the gradient operator: its rest area, or 0
    std::vector<int> anchors;          // the anchored vertices, ascending
};

// `handles` and `frozen` are vertex indices below gradient.vertexCount(); a vertex in both
// is a handle (it moves: the caller asked for it by name). Duplicates are harmless.
ConstraintRegions constraintRegions(const GradientOperator& gradient, std::span<const int> handles,
                                    std::span<const int> frozen);

}  // namespace marionette::meshik
