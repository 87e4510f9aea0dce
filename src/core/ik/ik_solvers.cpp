// The table of IK solvers. A new solver: one file with its make function, one line here.
#include <algorithm>

#include "core/ik/ik_solver.hpp"

namespace marionette {

namespace {
const IkSolverInfo kSolvers[] = {
    {"two-bone", "Two-bone", "analytic, exact; a chain of 2 (elbow or knee plane kept, or set by a pole)", 1, 2, false,
     makeTwoBoneSolver},
    {"ccd", "CCD", "cyclic coordinate descent, any chain", 10000, 0, false, makeCcdSolver},
    {"fabrik", "FABRIK", "forward and backward reaching, any chain", 3000, 0, false, makeFabrikSolver},
    {"dls", "Damped least squares", "Jacobian, every goal and pin at once; orientations, weights", 200, 0, true,
     makeDlsSolver},
};
}  // namespace

std::span<const IkSolverInfo> ikSolvers() { return kSolvers; }

const IkSolverInfo* findIkSolver(std::string_view id) {
    for (const IkSolverInfo& s : kSolvers)
        if (id == s.id) return &s;
    return nullptr;
}

const IkSolverInfo& defaultIkSolver(int chainLength) { return *findIkSolver(chainLength == 2 ? "two-bone" : "dls"); }

float skeletonSize(const Skeleton& skeleton) {
    if (skeleton.empty()) return 0.0f;
    Vec3 lo = skeleton.restWorld(0).translation(), hi = lo;
    for (int j = 1; j < skeleton.size(); ++j) {
        lo = lo.cwiseMin(skeleton.restWorld(j).translation());
        hi = hi.cwiseMax(skeleton.restWorld(j).translation());
    }
    return (hi - lo).maxCoeff();
}

}  // namespace marionette
