// The sparse Cholesky factor of mesh IK's normal matrix, factored once per handle set and
// then solved against many right-hand sides at once.
//
// Factorization is Eigen's SimplicialLLT with an AMD ordering (P A P^T = L L^T). The solve
// is our own: Eigen's walks the whole factor once per right-hand side, and mesh IK has
// 3 (k + 1) of them per Gauss-Newton step (x, y, z for the positions and for each of the k
// examples). Here the right-hand sides are the columns of a row-major block, so each entry
// of L is read once for all of them and the inner loop runs along a contiguous row (half
// the time of Eigen's solve for 18 columns on Model1).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

namespace marionette::meshik {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class SparseCholesky {
public:
    // Factors the symmetric matrix whose lower triangle is `lower`; false when it is not
    // (numerically) positive definite.
    bool factor(const Eigen::SparseMatrix<double>& lower);
    int size() const { return size_; }
    long factorNonZeros() const;

    // x = A^-1 b for every column of b at once; x may not alias b.
    void solve(const RowMatrix& b, RowMatrix& x) const;

private:
    Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
    mutable RowMatrix work_;
    int size_ = 0;
};

}  // namespace marionette::meshik
