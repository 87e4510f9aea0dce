#include "core/meshik/sparse_cholesky.hpp"

namespace marionette::meshik {

bool SparseCholesky::factor(const Eigen::SparseMatrix<double>& lower) {
    size_ = static_cast<int>(lower.rows());
    llt_.compute(lower);
    return llt_.info() == Eigen::Success;
}

long SparseCholesky::factorNonZeros() const { return static_cast<long>(llt_.matrixL().nestedExpression().nonZeros()); }

void SparseCholesky::solve(const RowMatrix& b, RowMatrix& x) const {
    const auto& L = llt_.matrixL().nestedExpression();  // compressed columns, diagonal first in each
    const int* permutation = llt_.permutationP().indices().data();
    const int n = size_;
    const Eigen::Index m = b.cols();
    work_.resize(n, m);
    for (int i = 0; i < n; ++i) work_.row(permutation[i]) = b.row(i);

    const int* start = L.outerIndexPtr();
    const int* row = L.innerIndexPtr();
    const double* value = L.valuePtr();
    double* y = work_.data();
    // L y = P b, column by column: y_j is final once the columns before it have been applied.
    for (int j = 0; j < n; ++j) {
        double* yj = y + j * m;
        const double inverse = 1.0 / value[start[j]];
        for (Eigen::Index c = 0; c < m; ++c) yj[c] *= inverse;
        for (int p = start[j] + 1; p < start[j + 1]; ++p) {
            double* yi = y + row[p] * m;
            const double l = value[p];
            for (Eigen::Index c = 0; c < m; ++c) yi[c] -= l * yj[c];
        }
    }
    // L^T z = y, from the last row up: row j of L^T is column j of L.
    for (int j = n - 1; j >= 0; --j) {
        double* zj = y + j * m;
        for (int p = start[j] + 1; p < start[j + 1]; ++p) {
            const double* zi = y + row[p] * m;
            const double l = value[p];
            for (Eigen::Index c = 0; c < m; ++c) zj[c] -= l * zi[c];
        }
        const double inverse = 1.0 / value[start[j]];
        for (Eigen::Index c = 0; c < m; ++c) zj[c] *= inverse;
    }
    x.resize(n, m);
    for (int i = 0; i < n; ++i) x.row(i) = work_.row(permutation[i]);
}

}  // namespace marionette::meshik
