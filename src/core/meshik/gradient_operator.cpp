#include "core/meshik/gradient_operator.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace marionette::meshik {

GradientOperator::GradientOperator(std::span<const Vec3> rest, std::span<const Triangle> triangles)
    : vertexCount_(static_cast<int>(rest.size())) {
    frames_.reserve(triangles.size());
    triangleOfFrame_.reserve(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
        const Triangle& tri = triangles[t];
        const Eigen::Vector3d p0 = rest[tri[0]].cast<double>(), p1 = rest[tri[1]].cast<double>(),
                              p2 = rest[tri[2]].cast<double>();
        const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0, n = e1.cross(e2);
        const double twiceArea = n.norm();
        const double longest = std::max({e1.norm(), e2.norm(), (p2 - p1).norm()});
        if (!(twiceArea > kMinShape * longest * longest)) continue;  // height < kMinShape * longest; also NaN
        TriangleFrame f;
        f.vertices = {tri[0], tri[1], tri[2]};
        f.area = 0.5 * twiceArea;
        const Eigen::Vector3d a = e1.normalized(), b = (n / twiceArea).cross(a);
        f.plane.col(0) = a;
        f.plane.col(1) = b;
        Eigen::Matrix2d edges;  // the rest edges in (a, b)
        edges << a.dot(e1), a.dot(e2), b.dot(e1), b.dot(e2);
        const Eigen::Matrix2d inv = edges.inverse();
        f.hatGradients[1] = inv.row(0).transpose();
        f.hatGradients[2] = inv.row(1).transpose();
        f.hatGradients[0] = -(f.hatGradients[1] + f.hatGradients[2]);
        Eigen::Matrix3d v;
        v << e1, e2, n / std::sqrt(twiceArea);
        f.restEdgesInverse = v.inverse();
        totalArea_ += f.area;
        frames_.push_back(f);
        triangleOfFrame_.push_back(static_cast<int>(t));
    }
}

void GradientOperator::apply(const VertexField& x, TriangleField& out) const {
    out.resize(2 * frameCount(), 3);
    for (int j = 0; j < frameCount(); ++j) {
        const TriangleFrame& f = frames_[j];
        for (int k = 0; k < 2; ++k) {
            out.row(2 * j + k) = f.hatGradients[0][k] * x.row(f.vertices[0]) +
                                 f.hatGradients[1][k] * x.row(f.vertices[1]) +
                                 f.hatGradients[2][k] * x.row(f.vertices[2]);
        }
    }
}

void GradientOperator::applyTransposeWeighted(const TriangleField& field, std::span<const double> weights,
                                              VertexField& out) const {
    out.setZero(vertexCount_, 3);
    for (int j = 0; j < frameCount(); ++j) {
        const double w = weights[j];
        if (w == 0.0) continue;
        const TriangleFrame& f = frames_[j];
        const Eigen::RowVector3d r0 = w * field.row(2 * j), r1 = w * field.row(2 * j + 1);
        for (int i = 0; i < 3; ++i) out.row(f.vertices[i]) += f.hatGradients[i][0] * r0 + f.hatGradients[i][1] * r1;
    }
}

double GradientOperator::weightedDot(const TriangleField& a, const TriangleField& b, std::span<const double> weights) {
    double sum = 0.0;
    const auto frames = static_cast<Eigen::Index>(weights.size());
    for (Eigen::Index j = 0; j < frames; ++j) {
        if (weights[j] == 0.0) continue;
        sum += weights[j] * (a.row(2 * j).dot(b.row(2 * j)) + a.row(2 * j + 1).dot(b.row(2 * j + 1)));
    }
    return sum;
}

Eigen::SparseMatrix<double> GradientOperator::normalMatrix(std::span<const double> weights, std::span<const int> column,
                                                           int size) const {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(6 * frames_.size());
    for (int j = 0; j < frameCount(); ++j) {
        const double w = weights[j];
        if (w == 0.0) continue;
        const TriangleFrame& f = frames_[j];
        for (int r = 0; r < 3; ++r) {
            const int row = column[f.vertices[r]];
            if (row < 0) continue;
            for (int c = 0; c < 3; ++c) {
                const int col = column[f.vertices[c]];
                if (col < 0 || col > row) continue;
                entries.emplace_back(row, col, w * f.hatGradients[r].dot(f.hatGradients[c]));
            }
        }
    }
    Eigen::SparseMatrix<double> m(size, size);
    m.setFromTriplets(entries.begin(), entries.end());
    return m;
}

}  // namespace marionette::meshik
