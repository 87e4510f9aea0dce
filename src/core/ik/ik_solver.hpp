// The IK solvers, as a table: two-bone, CCD, FABRIK and damped least squares. The `ik`
// command's --solver choices and the viewer's IK tool read it; a new solver is one file with
// its make function plus one line in ik_solvers.cpp.
//
// Each solver turns the joints of the chains the problem implies (ik_chain.hpp) and writes
// the result into the pose: the kernels compute one rotation correction per chain joint
// (rotation' = rotation * correction) and the solver applies them. None allocates per call
// once it has solved a problem of the same shape: an IkSolver keeps its scratch space.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "core/ik/ik_problem.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

class IkSolver {
public:
    virtual ~IkSolver() = default;
    // Solves `problem` from `pose`, which it changes in place. `world` must hold forward
    // kinematics of `pose` (one transform per joint) and is kept up to date with it.
    virtual const IkReport& solve(const Skeleton& skeleton, const IkProblem& problem, Pose& pose,
                                  AffineList& world) = 0;
};

struct IkSolverInfo {
    const char* id;       // --solver value
    const char* label;    // for menus
    const char* summary;  // one line for --help
    int defaultIterations;
    int fixedChain;       // the chain length the solver needs (2 for two-bone), 0: any
    bool allGoalsAtOnce;  // solves every goal and pin together (else one chain after another)
    std::unique_ptr<IkSolver> (*make)();
};

std::span<const IkSolverInfo> ikSolvers();
const IkSolverInfo* findIkSolver(std::string_view id);
// The default: two-bone for a chain of 2, damped least squares otherwise.
const IkSolverInfo& defaultIkSolver(int chainLength);

// Each solver's make function (one file each).
std::unique_ptr<IkSolver> makeTwoBoneSolver();
std::unique_ptr<IkSolver> makeCcdSolver();
std::unique_ptr<IkSolver> makeFabrikSolver();
std::unique_ptr<IkSolver> makeDlsSolver();

// The length of a skeleton for tolerances: the largest side of the box around its rest
// joints (the height of a standing figure). The `ik` command's default tolerance is 1e-4 of it.
float skeletonSize(const Skeleton& skeleton);

}  // namespace marionette
