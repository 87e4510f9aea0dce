// Mesh-based inverse kinematics (Sumner, Zwicker, Gotsman and Popovic, SIGGRAPH 2005):
// the vertex positions x and blending weights w that minimize the feature distance
//
//     E(x, w) = sum_j area_j || G_j x - f_j(w) ||^2      (feature_space.hpp, gradient_operator.hpp)
//
// with the handles at their targets and the frozen region where it is.
//
// Gauss-Newton, as in the paper. Linearize f about the current weights, f(w + d) ~ f(w) +
// J d; the problem in (x, d) is then linear least squares, and its normal matrix has a
// sparse block G^T W G (the cotangent Laplacian over the free vertices: the same for x, y
// and z, and independent of w and of where the handles are) bordered by a few dense columns
// (one per example). The sparse block is factored once per set of pinned vertices (sparse
// Cholesky) and reused: each step is 3 (k + 1) back-substitutions for k examples, then a
// k x k system for d (the Schur complement), with sum(d) = 0 so the weights stay affine.
// A step that would raise E is halved (rarely needed). The weights are kept between calls:
// each drag update starts from the last one's (the warm start).
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <vector>

#include "core/meshik/constraint_regions.hpp"
#include "core/meshik/feature_space.hpp"
#include "core/meshik/sparse_cholesky.hpp"

namespace marionette::meshik {

struct SolveOptions {
    int maxIterations = 20;           // Gauss-Newton steps; 0 only places the mesh for the current weights
    double relativeTolerance = 1e-9;  // stop when a step lowers E by less than this fraction
};

struct SolveReport {
    int iterations = 0;      // Gauss-Newton steps taken
    bool converged = false;  // stopped by the tolerance (or an exact fit), not by maxIterations
    double energy = 0.0;     // E at the returned x and w
    double residual = 0.0;   // sqrt(E / area): the RMS distance from the feature space, per unit area
    double seconds = 0.0;
};

class MeshIkSolver {
public:
    explicit MeshIkSolver(FeatureSpacePtr space);
    ~MeshIkSolver();
    MeshIkSolver(MeshIkSolver&&) noexcept;
    MeshIkSolver& operator=(MeshIkSolver&&) noexcept;

    const FeatureSpace& space() const { return *space_; }
    const FeatureSpacePtr& spacePtr() const { return space_; }

    // Pins the handles (moved by solve) and the frozen vertices (kept where positions() has
    // them now), and factors the normal matrix over the free vertices: the one expensive
    // call, to make when the set changes, not while a handle moves. Every index must be
    // below the vertex count; a vertex both a handle and frozen is a handle.
    void setConstraints(std::span<const int> handles, std::span<const int> frozen = {});
    const std::vector<int>& handles() const { return handles_; }
    const std::vector<int>& frozen() const { return frozen_; }
    const ConstraintRegions& regions() const { return regions_; }
    int factorizations() const { return factorizations_; }
    double lastFactorizationSeconds() const { return factorSeconds_; }

    // Gauss-Newton from the current weights with handle i at targets[i] (one per handle).
    SolveReport solve(std::span<const Vec3> targets, const SolveOptions& options = {});

    // A cold start: of the examples alone (weight 1) and their average, the weights whose
    // mesh best fits handles at `targets`. Costs one back-substitution per candidate.
    void startFromBestExample(std::span<const Vec3> targets);

    // The weights, one per example, summing to one. setWeights normalizes what it is given
    // (a zero sum gives the average) and takes effect at the next solve.
    std::span<const double> weights() const { return weights_; }
    void setWeights(std::span<const double> weights);

    // The mesh: the rest at first, then the last solve's result. Setting it (before
    // setConstraints) chooses where frozen vertices and anchors stay.
    const std::vector<Vec3>& positions() const { return positions_; }
    void setPositions(std::span<const Vec3> positions);

private:
    struct Evaluation;
    // Everything at weights w: f(w), the best free vertices, E; with the Jacobians, also
    // d f / d w and how the free vertices follow each weight.
    void evaluate(std::span<const double> w, Evaluation& e, bool withJacobians);
    void addJacobians(Evaluation& e);  // computes d f / d w at e's weights, then solves
    void pinTargets(std::span<const Vec3> targets);
    void storePositions(const Evaluation& e);
    // Rows of a vertex field at the unknowns, into columns [column, column + 3) of `out`.
    void gatherUnknowns(const VertexField& field, RowMatrix& out, Eigen::Index column) const;

    FeatureSpacePtr space_;
    std::vector<int> handles_, frozen_;
    ConstraintRegions regions_;
    std::unique_ptr<SparseCholesky> factor_;  // behind a pointer: Eigen's solvers cannot move
    bool constrained_ = false;                // setConstraints has run (solve runs it with no handles otherwise)
    VertexField pinned_;                      // the pinned vertices' positions, zero at the unknowns
    TriangleField pinnedGradient_;            // G pinned_, once per solve
    std::vector<double> weights_;
    std::vector<Vec3> positions_;
    int factorizations_ = 0;
    double factorSeconds_ = 0.0;
    // Kept between calls so that a drag allocates nothing per update.
    std::unique_ptr<Evaluation> current_, trial_;
    TriangleField difference_;
    VertexField spread_, full_;
    RowMatrix rhs_;
};

}  // namespace marionette::meshik
