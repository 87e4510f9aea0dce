#include "core/meshik/meshik_solver.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace marionette::meshik {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A step is halved at most this often before the weights count as converged.
constexpr int kStepHalvings = 8;
// E below this fraction of the area is an exact fit (rounding noise of a reproduced example).
constexpr double kExactFit = 1e-24;
}  // namespace

struct MeshIkSolver::Evaluation {
    std::vector<double> weights;
    TriangleField targets;   // f(w) [a b], frame by frame
    RowMatrix unknowns;      // the best free vertices for these weights (one row each)
    TriangleField residual;  // G x - f(w)
    double energy = 0.0;
    bool hasJacobians = false;
    std::vector<TriangleField> jacobians;  // d f / d w_i
    RowMatrix jacobianRhs;                 // (G^T W J_i) at the unknowns, 3 columns per example
    RowMatrix jacobianSolved;              // (G^T W G)^-1 of it: how the free vertices follow w_i
};

MeshIkSolver::MeshIkSolver(FeatureSpacePtr space)
    : space_(std::move(space)),
      factor_(std::make_unique<SparseCholesky>()),
      current_(std::make_unique<Evaluation>()),
      trial_(std::make_unique<Evaluation>()) {
    const int k = space_->exampleCount();
    if (k < 1) throw std::invalid_argument("mesh IK needs at least one example");
    weights_.assign(static_cast<std::size_t>(k), 1.0 / k);
    positions_ = space_->restPositions();
}

MeshIkSolver::~MeshIkSolver() = default;
MeshIkSolver::MeshIkSolver(MeshIkSolver&&) noexcept = default;
MeshIkSolver& MeshIkSolver::operator=(MeshIkSolver&&) noexcept = default;

void MeshIkSolver::setWeights(std::span<const double> w) {
    assert(w.size() == weights_.size());
    double sum = 0.0;
    for (double x : w) sum += x;
    if (!(std::abs(sum) > 1e-12)) {
        std::fill(weights_.begin(), weights_.end(), 1.0 / static_cast<double>(weights_.size()));
        return;
    }
    for (std::size_t i = 0; i < w.size(); ++i) weights_[i] = w[i] / sum;
}

void MeshIkSolver::setPositions(std::span<const Vec3> positions) {
    assert(positions.size() == positions_.size());
    positions_.assign(positions.begin(), positions.end());
}

void MeshIkSolver::setConstraints(std::span<const int> handles, std::span<const int> frozen) {
    const auto start = Clock::now();
    const GradientOperator& G = space_->gradient();
    handles_.assign(handles.begin(), handles.end());
    frozen_.assign(frozen.begin(), frozen.end());
    regions_ = constraintRegions(G, handles_, frozen_);

    pinned_.setZero(G.vertexCount(), 3);
    for (int v = 0; v < G.vertexCount(); ++v)
        if (regions_.unknown[v] < 0) pinned_.row(v) = positions_[v].cast<double>().transpose();
    constrained_ = true;
    // Every piece has a pinned vertex, so the matrix is positive definite; failing here
    // means the mesh's numbers are beyond double precision.
    if (regions_.unknownCount > 0 &&
        !factor_->factor(G.normalMatrix(regions_.frameWeights, regions_.unknown, regions_.unknownCount)))
        throw std::runtime_error("mesh IK: the sparse Cholesky factorization failed (numerically singular mesh)");
    ++factorizations_;
    factorSeconds_ = secondsSince(start);
}

void MeshIkSolver::pinTargets(std::span<const Vec3> targets) {
    if (!constrained_) setConstraints({}, {});
    assert(targets.size() == handles_.size());
    for (std::size_t i = 0; i < handles_.size(); ++i) pinned_.row(handles_[i]) = targets[i].cast<double>().transpose();
    space_->gradient().apply(pinned_, pinnedGradient_);
}

void MeshIkSolver::gatherUnknowns(const VertexField& field, RowMatrix& out, Eigen::Index column) const {
    for (int v = 0; v < static_cast<int>(regions_.unknown.size()); ++v) {
        const int u = regions_.unknown[v];
        if (u >= 0) out.block<1, 3>(u, column) = field.row(v);
    }
}

void MeshIkSolver::evaluate(std::span<const double> w, Evaluation& e, bool withJacobians) {
    const GradientOperator& G = space_->gradient();
    const std::vector<double>& frameWeights = regions_.frameWeights;
    e.weights.assign(w.begin(), w.end());
    e.hasJacobians = false;
    space_->evaluate(w, e.targets, withJacobians ? &e.jacobians : nullptr);

    // The free vertices for these weights: (G^T W G) x_u = G^T W (f - G x_pinned).
    full_ = pinned_;
    if (regions_.unknownCount > 0) {
        difference_ = e.targets - pinnedGradient_;
        G.applyTransposeWeighted(difference_, frameWeights, spread_);
        rhs_.resize(regions_.unknownCount, 3);
        gatherUnknowns(spread_, rhs_, 0);
        factor_->solve(rhs_, e.unknowns);
        for (int v = 0; v < G.vertexCount(); ++v)
            if (regions_.unknown[v] >= 0) full_.row(v) = e.unknowns.row(regions_.unknown[v]);
    }
    G.apply(full_, e.residual);
    e.residual -= e.targets;
    e.energy = GradientOperator::weightedDot(e.residual, e.residual, frameWeights);
    if (!withJacobians) return;

    const int k = space_->exampleCount();
    e.jacobianRhs.resize(regions_.unknownCount, 3 * k);
    for (int i = 0; i < k; ++i) {
        G.applyTransposeWeighted(e.jacobians[i], frameWeights, spread_);
        gatherUnknowns(spread_, e.jacobianRhs, 3 * i);
    }
    if (regions_.unknownCount > 0)
        factor_->solve(e.jacobianRhs, e.jacobianSolved);
    else
        e.jacobianSolved.resize(0, 3 * k);
    e.hasJacobians = true;
}

void MeshIkSolver::addJacobians(Evaluation& e) {
    const std::vector<double> w = e.weights;
    evaluate(w, e, true);
}

void MeshIkSolver::storePositions(const Evaluation& e) {
    const int n = space_->gradient().vertexCount();
    for (int v = 0; v < n; ++v) {
        const int u = regions_.unknown[v];
        const Eigen::Vector3d p =
            u >= 0 ? Eigen::Vector3d(e.unknowns.row(u).transpose()) : Eigen::Vector3d(pinned_.row(v).transpose());
        positions_[v] = p.cast<float>();
    }
}

void MeshIkSolver::startFromBestExample(std::span<const Vec3> targets) {
    pinTargets(targets);
    const int k = space_->exampleCount();
    std::vector<double> best = weights_, w(static_cast<std::size_t>(k));
    double bestEnergy = std::numeric_limits<double>::infinity();
    for (int candidate = 0; candidate <= k; ++candidate) {
        for (int i = 0; i < k; ++i) w[i] = candidate == k ? 1.0 / k : (i == candidate ? 1.0 : 0.0);
        evaluate(w, *trial_, false);
        if (trial_->energy < bestEnergy) {
            bestEnergy = trial_->energy;
            best = w;
        }
    }
    weights_ = best;
}

SolveReport MeshIkSolver::solve(std::span<const Vec3> targets, const SolveOptions& options) {
    const auto start = Clock::now();
    pinTargets(targets);
    const int k = space_->exampleCount();
    const double area = std::max(space_->gradient().totalArea(), std::numeric_limits<double>::min());
    SolveReport report;

    // One example: f is fixed and the first evaluation is the exact answer.
    report.converged = k == 1;
    evaluate(weights_, *current_, k > 1 && options.maxIterations > 0);
    for (int iteration = 0; iteration < options.maxIterations && !report.converged; ++iteration) {
        Evaluation& now = *current_;
        if (now.energy <= kExactFit * area) {
            report.converged = true;
            break;
        }
        if (!now.hasJacobians) addJacobians(now);

        // The Schur complement: H d = b, with H_ik = <J_i, J_k> - <G^T W J_i, (G^T W G)^-1 G^T W J_k>
        // and b_i = <J_i, G x - f> (the x-part of the gradient vanishes at the optimal x).
        Eigen::MatrixXd system = Eigen::MatrixXd::Zero(k + 1, k + 1);
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k + 1);
        for (int i = 0; i < k; ++i) {
            rhs[i] = GradientOperator::weightedDot(now.jacobians[i], now.residual, regions_.frameWeights);
            for (int j = 0; j <= i; ++j) {
                const double h =
                    GradientOperator::weightedDot(now.jacobians[i], now.jacobians[j], regions_.frameWeights) -
                    now.jacobianRhs.middleCols<3>(3 * i).cwiseProduct(now.jacobianSolved.middleCols<3>(3 * j)).sum();
                system(i, j) = system(j, i) = h;
            }
        }
        // A whisper of damping keeps H invertible when two examples agree; the last row and
        // column keep sum(d) = 0 (a Lagrange multiplier), so the weights stay affine.
        const double damping = 1e-10 * std::max(system.topLeftCorner(k, k).trace() / k, 1e-300);
        for (int i = 0; i < k; ++i) {
            system(i, i) += damping;
            system(i, k) = system(k, i) = 1.0;
        }
        const Eigen::VectorXd step = system.fullPivLu().solve(rhs).head(k);

        // Take the step, halving it while it would raise E.
        double scale = 1.0;
        bool lowered = false;
        std::vector<double> w(static_cast<std::size_t>(k));
        for (int halving = 0; halving <= kStepHalvings && !lowered; ++halving, scale *= 0.5) {
            for (int i = 0; i < k; ++i) w[i] = now.weights[i] + scale * step[i];
            evaluate(w, *trial_, false);
            lowered = trial_->energy <= now.energy;
        }
        if (!lowered) {
            report.converged = true;  // no step lowers E any more: a minimum, up to rounding
            break;
        }
        const double drop = now.energy - trial_->energy;
        const double stepSize = 2.0 * scale * step.lpNorm<Eigen::Infinity>();  // the loop halved once more
        std::swap(current_, trial_);
        ++report.iterations;
        if (drop <= options.relativeTolerance * trial_->energy || stepSize < 1e-12) report.converged = true;
    }
    if (current_->energy <= kExactFit * area) report.converged = true;

    weights_ = current_->weights;
    storePositions(*current_);
    report.energy = current_->energy;
    report.residual = std::sqrt(current_->energy / area);
    report.seconds = secondsSince(start);
    return report;
}

}  // namespace marionette::meshik
