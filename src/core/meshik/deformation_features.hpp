// Features of an example mesh (Sumner et al. 2005, section 3): the deformation gradient of
// every triangle relative to the rest mesh, split into a rotation and a stretch.
//
// The deformation gradient T maps the rest triangle's edges and its fourth vertex to the
// example's: T [e1 e2 n/sqrt|n|] = [e1' e2' n'/sqrt|n'|] (the fourth vertex along the normal,
// scaled so that it follows the triangle's size). The polar decomposition T = R S gives a
// rotation R (determinant +1) and a symmetric stretch S; mesh IK blends log R and S.
#pragma once

#include <span>
#include <vector>

#include "core/meshik/gradient_operator.hpp"
#include "core/meshik/rotation_log.hpp"

namespace marionette::meshik {

// T for one triangle whose deformed corners are x0, x1, x2.
Mat3d deformationGradient(const TriangleFrame& rest, const Vec3d& x0, const Vec3d& x1, const Vec3d& x2);

// T = rotation * stretch, rotation a proper rotation, stretch symmetric. For an inverted
// triangle (det T < 0) the stretch takes the negative eigenvalue, so the rotation stays a
// rotation. Defined for every T, singular ones included (from the SVD).
struct PolarDecomposition {
    Mat3d rotation;
    Mat3d stretch;
};
PolarDecomposition polarDecomposition(const Mat3d& T);

// One example, one entry per frame of the gradient operator: log R_j, and S_j applied to
// the rest plane, S_j [a_j b_j] (all that the solve ever uses of S_j: see gradient_operator.hpp).
struct ExampleFeatures {
    std::vector<Vec3d> rotationLogs;
    std::vector<Plane> planeStretches;
};
// `positions` are the example's vertices, in the rest mesh's order.
ExampleFeatures exampleFeatures(const GradientOperator& gradient, std::span<const Vec3> positions);

}  // namespace marionette::meshik
