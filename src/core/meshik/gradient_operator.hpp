// The linear part of mesh IK: G, which maps vertex positions to the deformation gradient
// of every triangle, and its normal matrix G^T W G.
//
// Deformation gradients with "the usual fourth vertex" (Sumner and Popovic 2004: v4 = v1 +
// n / sqrt|n| on the rest and on the deformed triangle) are not linear in the deformed
// vertices: n is a cross product. Deformation transfer makes the fourth vertices unknowns
// of their own. Each one appears in one triangle's term only, so it can be eliminated
// exactly: what remains is the triangle's gradient restricted to its rest plane,
//     T_j [a_j b_j] = [x1 - x0, x2 - x0] E_j^-1,
// with [a_j b_j] an orthonormal basis of the rest plane and E_j the rest edges in it, and
// the target f_j [a_j b_j] (the feature applied to the same basis). The minimizer over the
// vertices is the same as with the fourth vertices as unknowns (tests/meshik checks this),
// with a third of the unknowns. The normal matrix of this G, weighted by the rest areas W,
// is the cotangent Laplacian: the same sparse matrix for x, y and z.
//
// Fields on triangles are `TriangleField`s: two rows per triangle (the plane axes a, b),
// three columns (x, y, z): row 2j + k, column c is d(x_c)/d(axis k) on triangle j.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette::meshik {

using TriangleField = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using VertexField = Eigen::Matrix<double, Eigen::Dynamic, 3>;  // one row per vertex
using Plane = Eigen::Matrix<double, 3, 2>;                     // the columns a, b

// One rest triangle as G sees it.
struct TriangleFrame {
    std::array<std::uint32_t, 3> vertices{};
    std::array<Eigen::Vector2d, 3> hatGradients;  // grad of each vertex's hat function, in (a, b)
    Plane plane;                                  // a = edge 0->1, b = n x a
    Eigen::Matrix3d restEdgesInverse;             // [e1 e2 n/sqrt|n|]^-1: features use the fourth vertex
    double area = 0.0;
};

class GradientOperator {
public:
    GradientOperator() = default;
    // Degenerate rest triangles are left out: those whose height is below kMinShape times
    // their longest edge (zero-area triangles and needles, whose gradient is rounding noise;
    // Model3 has zero-area ones). They carry no area, so the energy hardly notices.
    // `triangleOfFrame` says which mesh triangle each kept frame is.
    static constexpr double kMinShape = 1e-6;
    GradientOperator(std::span<const Vec3> rest, std::span<const Triangle> triangles);

    int vertexCount() const { return vertexCount_; }
    int frameCount() const { return static_cast<int>(frames_.size()); }
    const std::vector<TriangleFrame>& frames() const { return frames_; }
    const std::vector<int>& triangleOfFrame() const { return triangleOfFrame_; }
    double totalArea() const { return totalArea_; }

    // out = G x (2 rows per frame).
    void apply(const VertexField& x, TriangleField& out) const;
    // out = G^T diag(weights) f: `weights` has one entry per frame (0 leaves it out).
    void applyTransposeWeighted(const TriangleField& f, std::span<const double> weights, VertexField& out) const;
    // sum over frames of weights_j * <a_j, b_j> over the frame's two rows: the weighted
    // inner product of two triangle fields.
    static double weightedDot(const TriangleField& a, const TriangleField& b, std::span<const double> weights);
    // G^T diag(weights) G restricted to the vertices with column[v] >= 0 (column[v] is the
    // vertex's row and column in the result), lower triangle and diagonal only.
    Eigen::SparseMatrix<double> normalMatrix(std::span<const double> weights, std::span<const int> column,
                                             int size) const;

private:
    int vertexCount_ = 0;
    std::vector<TriangleFrame> frames_;
    std::vector<int> triangleOfFrame_;
    double totalArea_ = 0.0;
};

}  // namespace marionette::meshik
