#include "core/meshik/deformation_features.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

namespace marionette::meshik {

Mat3d deformationGradient(const TriangleFrame& rest, const Vec3d& x0, const Vec3d& x1, const Vec3d& x2) {
    const Vec3d e1 = x1 - x0, e2 = x2 - x0, n = e1.cross(e2);
    const double length = std::sqrt(n.norm());
    Mat3d deformed;
    // A collapsed example triangle has no normal: its fourth vertex stays on the triangle,
    // and T is singular (S gets a zero eigenvalue), which the decomposition handles.
    deformed << e1, e2, (length > 0.0 ? Vec3d(n / length) : Vec3d::Zero());
    return deformed * rest.restEdgesInverse;
}

PolarDecomposition polarDecomposition(const Mat3d& T) {
    const Eigen::JacobiSVD<Mat3d> svd(T, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Mat3d& U = svd.matrixU();
    const Mat3d& V = svd.matrixV();
    Eigen::Vector3d sigma = svd.singularValues();
    Eigen::Vector3d flip(1.0, 1.0, 1.0);
    if ((U * V.transpose()).determinant() < 0.0) {
        flip.z() = -1.0;  // the smallest singular value takes the reflection
        sigma.z() = -sigma.z();
    }
    return {U * flip.asDiagonal() * V.transpose(), V * sigma.asDiagonal() * V.transpose()};
}

ExampleFeatures exampleFeatures(const GradientOperator& gradient, std::span<const Vec3> positions) {
    ExampleFeatures out;
    const auto frames = static_cast<std::size_t>(gradient.frameCount());
    out.rotationLogs.resize(frames);
    out.planeStretches.resize(frames);
    for (std::size_t j = 0; j < frames; ++j) {
        const TriangleFrame& f = gradient.frames()[j];
        const Mat3d T =
            deformationGradient(f, positions[f.vertices[0]].cast<double>(), positions[f.vertices[1]].cast<double>(),
                                positions[f.vertices[2]].cast<double>());
        const PolarDecomposition p = polarDecomposition(T);
        out.rotationLogs[j] = rotationLog(p.rotation);
        out.planeStretches[j] = p.stretch * f.plane;
    }
    return out;
}

}  // namespace marionette::meshik
