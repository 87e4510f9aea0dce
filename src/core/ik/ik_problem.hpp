// What an IK solve is asked to do, and what it reports back. Plain values shared by every
// solver of the table (ik_solver.hpp), the `ik` command and the viewer's IK tool.
//
// Everything is in the character's own space (what `marionette joints` prints): an
// instance's placement is applied outside.
#pragma once

#include <optional>
#include <vector>

#include "core/math.hpp"

namespace marionette {

class JointLimits;

// One joint to bring to a target.
struct IkGoal {
    int effector = -1;
    Vec3 target = Vec3::Zero();
    // The effector's world rotation as well (damped least squares only; the others reach
    // the position and leave the effector's orientation to follow).
    std::optional<Quat> orientation;
    float weight = 1.0f;             // damped least squares: this goal's share against the others
    // Damped least squares: a radian of orientation error counts like this many skeleton
    // sizes (skeletonSize) of distance.
    float orientationWeight = 1.0f;
    // Two-bone: a point the middle joint (elbow, knee) bends towards. Without one, the
    // chain keeps the plane it bends in now.
    std::optional<Vec3> pole;
};

struct IkSettings {
    // How many joints above each effector turn; 0: up to the root, or to the first pinned
    // joint (which turns in place and stays where it is).
    int chainLength = 0;
    // Iterations at most; 0: the solver's default (IkSolverInfo::defaultIterations).
    int iterations = 0;
    // A goal within this distance of its target counts as reached; the solvers stop there.
    float tolerance = 1e-4f;
    // Two-bone: the last `softness` fraction of the reach is approached softly, so the
    // chain does not snap straight as the target passes full extension (0: exact).
    float softness = 0.0f;
    // Damped least squares: the root may also move (pelvis drags with the feet pinned).
    bool translateRoot = false;
};

struct IkProblem {
    std::vector<IkGoal> goals;
    std::vector<int> pins;            // joints that stay where they are
    const JointLimits* limits = nullptr;  // none: every joint turns freely
    IkSettings settings;
};

// Per goal: how far it was left from its target, and what that took.
struct IkGoalReport {
    float distance = 0.0f;
    int iterations = 0;
    double seconds = 0.0;  // the time spent on this goal (all goals at once: the whole solve)
    bool reached = false;
};

struct IkReport {
    std::vector<IkGoalReport> goals;  // in the problem's order
    int iterations = 0;               // the whole solve's
    double seconds = 0.0;
    bool reached() const {
        for (const IkGoalReport& g : goals)
            if (!g.reached) return false;
        return true;
    }
};

}  // namespace marionette
