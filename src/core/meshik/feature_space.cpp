#include "core/meshik/feature_space.hpp"

#include <cassert>

namespace marionette::meshik {

FeatureSpace::FeatureSpace(std::span<const Vec3> rest, std::span<const Triangle> triangles,
                           const std::vector<ExampleMesh>& examples)
    : rest_(rest.begin(), rest.end()), triangles_(triangles.begin(), triangles.end()), gradient_(rest, triangles) {
    examples_.reserve(examples.size());
    for (const ExampleMesh& e : examples) {
        assert(e.positions.size() == rest.size());
        examples_.push_back(exampleFeatures(gradient_, e.positions));
        names_.push_back(e.name);
    }
}

void FeatureSpace::evaluate(std::span<const double> w, TriangleField& targets,
                            std::vector<TriangleField>* jacobians) const {
    assert(static_cast<int>(w.size()) == exampleCount());
    const int frames = gradient_.frameCount(), k = exampleCount();
    targets.resize(2 * frames, 3);
    if (jacobians) {
        jacobians->resize(static_cast<std::size_t>(k));
        for (auto& J : *jacobians) J.resize(2 * frames, 3);
    }
    for (int j = 0; j < frames; ++j) {
        Vec3d omega = Vec3d::Zero();
        Plane stretch = Plane::Zero();
        for (int i = 0; i < k; ++i) {
            omega += w[i] * examples_[i].rotationLogs[j];
            stretch += w[i] * examples_[i].planeStretches[j];
        }
        const Mat3d R = rotationExp(omega);
        const Plane f = R * stretch;
        targets.row(2 * j) = f.col(0).transpose();
        targets.row(2 * j + 1) = f.col(1).transpose();
        if (!jacobians) continue;
        // d/dw_i [exp(omega) S] = [J(omega) log R_ij]x exp(omega) S + exp(omega) S_ij.
        const Mat3d left = rotationExpLeftJacobian(omega);
        for (int i = 0; i < k; ++i) {
            const Vec3d u = left * examples_[i].rotationLogs[j];
            const Plane dS = R * examples_[i].planeStretches[j];
            TriangleField& J = (*jacobians)[static_cast<std::size_t>(i)];
            J.row(2 * j) = (u.cross(Vec3d(f.col(0))) + dS.col(0)).transpose();
            J.row(2 * j + 1) = (u.cross(Vec3d(f.col(1))) + dS.col(1)).transpose();
        }
    }
}

}  // namespace marionette::meshik
