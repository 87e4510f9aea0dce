// The nonlinear feature space of mesh IK (Sumner et al. 2005, section 4): the examples'
// features blended with weights w, triangle by triangle,
//
//     f_j(w) = exp( sum_i w_i log R_ij ) * ( sum_i w_i S_ij ),
//
// rotations through the matrix logarithm and exponential, stretches linearly. R_ij is the
// rotation of triangle j from its rest frame to example i, so the logarithms are taken
// about each triangle's rest orientation (identity = the rest). Expressing them in the
// triangle's own rest basis instead would give the same blend: log and exp commute with a
// change of basis.
//
// The weights are affine: they sum to one (the solver keeps them so). Then a feature that
// every example shares is reproduced exactly (an unconstrained sum would scale it), a
// single example is a single point and mesh IK is the linear deformation-transfer solve,
// and weights outside [0, 1] extrapolate (a limb bends further than any example), as in
// the paper.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/meshik/deformation_features.hpp"
#include "core/meshik/gradient_operator.hpp"

namespace marionette::meshik {

// An example: a deformed copy of the rest mesh (same vertices, same triangles).
struct ExampleMesh {
    std::string name;             // for panels and messages: a file name, "pose wave.pose", ...
    std::vector<Vec3> positions;  // in the rest mesh's vertex order
};

class FeatureSpace {
public:
    // The examples' vertex counts must match the rest's (example_sources.hpp checks files).
    FeatureSpace(std::span<const Vec3> rest, std::span<const Triangle> triangles,
                 const std::vector<ExampleMesh>& examples);

    const GradientOperator& gradient() const { return gradient_; }
    int exampleCount() const { return static_cast<int>(examples_.size()); }
    const std::vector<std::string>& exampleNames() const { return names_; }
    const std::vector<Vec3>& restPositions() const { return rest_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const ExampleFeatures& features(int example) const { return examples_[example]; }

    // targets = f(w) [a_j b_j] for every frame (the gradient operator's layout). With
    // `jacobians` (exampleCount() fields), also d targets / d w_i: in closed form, from the
    // exponential's left Jacobian (rotation_log.hpp).
    void evaluate(std::span<const double> weights, TriangleField& targets,
                  std::vector<TriangleField>* jacobians = nullptr) const;

private:
    std::vector<Vec3> rest_;
    std::vector<Triangle> triangles_;
    GradientOperator gradient_;
    std::vector<ExampleFeatures> examples_;
    std::vector<std::string> names_;
};

using FeatureSpacePtr = std::shared_ptr<const FeatureSpace>;

}  // namespace marionette::meshik
