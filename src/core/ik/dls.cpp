// Damped least squares (Levenberg-Marquardt on the Jacobian): every goal, with its position
// and optionally its orientation, and every pin, solved together over the union of the
// goals' chains.
//
// Each turning joint has three unknowns: a small rotation about the world axes or, for a
// joint with Euler ranges, its three Euler angles, so that its limits are bounds on them (an
// angle at a bound that the step would push past it is held there, and the step solved
// again without it). Clamping a free turn back into the ranges after each step instead let
// a dragged hand flip the arm between two frames (a turn of 1.6 radians for a cursor step
// of two pixels, in the Pose tool's test). The root may add three more unknowns, a
// translation. A goal's rows say how its effector moves for each. A pinned joint that some
// turning joint above it would carry away is held: it gets rows too, and its ancestors up
// to that joint turn to hold it. The pins are the first task: a step is the least-squares
// step for the pins plus the damped step for the goals within what leaves the pins still
// (the pins' null space). A held pin that does not turn for a goal also keeps its world
// rotation, so a pinned foot stays flat on the floor.
//
// After each step a few steps of the pins' task alone bring them back to within 1e-7 of
// the skeleton's size (what the linear step leaves is of second order). The damping adapts:
// a step that brings the goals closer with the pins back in place is kept and the damping
// eased; one that does not is undone and the damping raised, unless the pins could not be
// put back because a joint ran into its limit: that joint then leaves the system (its
// columns zero; a knee held straight cannot help to hold a foot). Every turn goes through
// the joint limits.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/ik/ik_chain.hpp"
#include "core/ik/ik_solver.hpp"
#include "core/ik/joint_limits.hpp"
#include "core/ik/rotation_math.hpp"

namespace marionette::ik {

namespace {

using MatrixX = Eigen::MatrixXd;
using VectorX = Eigen::VectorXd;

// In skeleton sizes (skeletonSize), or radians.
constexpr double kMaxTurn = 0.35;       // radians a joint may turn in one step
constexpr double kMaxShift = 0.1;       // how far the root may move in one step
constexpr double kPinWeight = 30.0;     // a pin's distance counts this many times a goal's in judging a step
constexpr double kPinTolerance = 1e-7;  // where the pins end
constexpr int kPinSteps = 6;
constexpr double kPinDamping = 1e-4;
constexpr double kStartDamping = 0.05, kLeastDamping = 1e-6, kMostDamping = 1e3;
constexpr int kActiveSetPasses = 4;

// [v]x: the matrix of the cross product with v.
Mat3d crossMatrix(const Vec3d& v) {
    Mat3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

struct Node {
    int joint = -1;
    int parent = -1;          // index into the nodes; -1: its parent's world transform is fixed
    int column = -1;          // its first unknown; -1: it does not turn
    bool holdsFrame = false;  // a held pin that does not turn: keeps its world rotation
    bool frozen = false;      // held at a limit: its unknowns are out of the system for now
    bool clamped = false;     // the last step ran it into a limit
    bool movesPins = false;   // it lies on a held pin's way up
    // A turning joint with Euler ranges: its unknowns are its three Euler angles (on top of
    // its rest rotation), kept within the ranges, rather than a turn about the world axes.
    bool euler = false;
    Vec3d angles = Vec3d::Zero(), savedAngles = Vec3d::Zero(), lo = Vec3d::Zero(), hi = Vec3d::Zero();
    Quatd rest = Quatd::Identity();
    Mat3d eulerAxes = Mat3d::Identity();  // world axes the x, y and z angles turn about, now
    Vec3d translation, scale;
    Quatd rotation, saved, loaded;
    Quatd heldFrame;
    // The fixed parent's world transform, for a node without a parent node.
    Mat3d fixedLinear;
    Vec3d fixedPosition;
    Quatd fixedFrame;
    // Forward kinematics.
    Quatd frame;
    Mat3d linear;
    Vec3d position;
};

struct Constraint {
    int node = -1;
    int row = 0;  // its first row in the goals' or the pins' system
    bool orientation = false;
    Vec3d target = Vec3d::Zero();
    Quatd targetFrame = Quatd::Identity();
    double weight = 1, orientationWeight = 1;
};

class DlsSolver final : public IkSolver {
public:
    const IkReport& solve(const Skeleton& skeleton, const IkProblem& problem, Pose& pose, AffineList& world) override;

private:
    void setUp(const Skeleton& skeleton, const IkProblem& problem, const Pose& pose, const AffineList& world);
    void forward();
    double goalError();  // fills goalError_; its squared norm
    double pinError();   // fills pinError_; the farthest pin's distance
    // What a step must lower: the goals' squared error and the pins', weighed more.
    double merit() const { return goalError_.squaredNorm() + kPinWeight * kPinWeight * pinError_.squaredNorm(); }
    bool goalsReached(double tolerance) const;
    void jacobian(const std::vector<Constraint>& constraints, int first, double weightScale, MatrixX& j) const;
    void goalStep(double damping);
    void pinStep();
    // A few steps of the pins' task alone, until they are back within the tolerance.
    double restorePins(double tolerance, int steps);
    // Turns the joints by step_ (scaled down to the largest allowed turn) through the limits.
    void apply();
    void save();
    void restore();
    // Marks the Euler angles at a bound that the step would push past it; true when any was new.
    bool blockOutward();

    SkeletonRanges ranges_;
    std::vector<char> pinned_, turns_, held_, inNodes_;
    std::vector<int> nodeOf_, chain_, path_;
    std::vector<Node> nodes_;
    std::vector<Constraint> goals_, pins_;
    std::vector<char> affects_;  // constraint x node: does the node's unknowns move the constraint?
    std::vector<char> blocked_;  // unknowns held at a bound this step (an Euler angle at its limit)
    int unknowns_ = 0, rootColumn_ = -1, rootNode_ = -1;
    int goalRows_ = 0, pinRows_ = 0;
    Vec3d rootSaved_ = Vec3d::Zero(), rootLoaded_ = Vec3d::Zero();
    const JointLimits* limits_ = nullptr;
    double size_ = 1;

    MatrixX jGoals_, jPins_, pinsSquare_, pinsSolved_, nullSpace_, jProjected_, goalsSquare_;
    VectorX goalError_, pinError_, projectedError_, step_, pinStep_, solved_;
    Eigen::LLT<MatrixX> pinsFactor_, goalsFactor_;
    IkReport report_;
};

void DlsSolver::setUp(const Skeleton& skeleton, const IkProblem& problem, const Pose& pose, const AffineList& world) {
    const int n = skeleton.size();
    if (!ranges_.isFor(skeleton)) ranges_ = SkeletonRanges(skeleton);
    limits_ = problem.limits;
    size_ = std::max(1e-12, static_cast<double>(skeletonSize(skeleton)));
    pinned_.assign(n, 0);
    turns_.assign(n, 0);
    held_.assign(n, 0);
    inNodes_.assign(n, 0);
    for (int p : problem.pins) pinned_[p] = 1;
    const int root = skeleton.root();

    // The goals' chains turn; the root moves when asked, or when a goal is the root itself.
    bool moveRoot = problem.settings.translateRoot;
    for (const IkGoal& g : problem.goals) {
        findChain(skeleton, ranges_, g.effector, problem.settings.chainLength, problem.pins, pinned_, false, chain_);
        for (int j : chain_) turns_[j] = 1;
        moveRoot = moveRoot || g.effector == root;
    }
    // A pin below a turning joint (anywhere, when the root moves) is held by its own
    // ancestors up to that joint. Holding one pin can make joints turn above another: repeat.
    for (bool changed = true; changed;) {
        changed = false;
        for (int p : problem.pins) {
            if (held_[p] || p == root) continue;
            path_.clear();
            bool hold = false;
            for (int j = skeleton.joint(p).parent; j >= 0; j = skeleton.joint(j).parent) {
                if (turns_[j]) {
                    hold = true;
                    break;
                }
                if (pinned_[j]) break;  // rigidly under another pin, which holds it
                if (j == root) {
                    hold = moveRoot;
                    break;
                }
                path_.push_back(j);
            }
            if (!hold) continue;
            held_[p] = 1;
            changed = true;
            for (int j : path_) turns_[j] = 1;
        }
    }

    // The nodes: each constraint and its ancestors up to the highest joint that moves it.
    auto addPath = [&](int from) {
        path_.clear();
        std::size_t top = 1;
        for (int j = from; j >= 0; j = skeleton.joint(j).parent) {
            path_.push_back(j);
            if (turns_[j] || (moveRoot && j == root)) top = path_.size();
        }
        for (std::size_t k = 0; k < top; ++k) inNodes_[path_[k]] = 1;
    };
    for (const IkGoal& g : problem.goals) addPath(g.effector);
    for (int p : problem.pins)
        if (held_[p]) addPath(p);
    nodes_.clear();
    nodeOf_.assign(n, -1);
    unknowns_ = 0;
    for (int j : skeleton.topologicalOrder()) {
        if (!inNodes_[j]) continue;
        Node node;
        node.joint = j;
        const int parent = skeleton.joint(j).parent;
        node.parent = parent >= 0 ? nodeOf_[parent] : -1;
        const Transform& t = pose[j];
        node.translation = toDouble(t.translation);
        node.scale = toDouble(t.scale);
        node.rotation = node.saved = node.loaded = toDouble(t.rotation).normalized();
        if (turns_[j]) {
            node.column = unknowns_;
            unknowns_ += 3;
            if (limits_ && limits_->eulerRange(j, node.lo, node.hi)) {
                node.euler = true;
                node.rest = limits_->restRotation(j);
                node.angles = limits_->nearestEuler(j, node.rotation).cwiseMax(node.lo).cwiseMin(node.hi);
                node.savedAngles = node.angles;
            }
        }
        node.holdsFrame = held_[j] && !turns_[j];
        node.heldFrame = rotationOf(world[j].linear().cast<double>());
        node.fixedLinear = parent >= 0 ? Mat3d(world[parent].linear().cast<double>()) : Mat3d::Identity();
        node.fixedPosition = parent >= 0 ? Vec3d(world[parent].translation().cast<double>()) : Vec3d::Zero();
        node.fixedFrame = rotationOf(node.fixedLinear);
        nodeOf_[j] = static_cast<int>(nodes_.size());
        nodes_.push_back(node);
    }
    rootNode_ = nodeOf_[root];
    rootColumn_ = -1;
    if (moveRoot && rootNode_ >= 0) {
        rootColumn_ = unknowns_;
        unknowns_ += 3;
        rootSaved_ = rootLoaded_ = nodes_[rootNode_].translation;
    }

    goals_.clear();
    pins_.clear();
    goalRows_ = pinRows_ = 0;
    for (const IkGoal& in : problem.goals) {
        Constraint c;
        c.node = nodeOf_[in.effector];
        c.row = goalRows_;
        c.target = toDouble(in.target);
        c.weight = in.weight;
        c.orientation = in.orientation.has_value();
        if (c.orientation) c.targetFrame = toDouble(*in.orientation).normalized();
        c.orientationWeight = in.orientationWeight;
        goalRows_ += c.orientation ? 6 : 3;
        goals_.push_back(c);
    }
    for (int p : problem.pins) {
        if (!held_[p]) continue;
        Constraint c;
        c.node = nodeOf_[p];
        c.row = pinRows_;
        c.target = world[p].translation().cast<double>();
        pinRows_ += 3;
        pins_.push_back(c);
    }

    // Which nodes move which constraint: those on its way up, but not past a held pin for a
    // goal below it (the pin's place is kept and its frame held, so nothing above it moves
    // the goal within the pins' null space).
    const int count = static_cast<int>(nodes_.size());
    const int goalCount = static_cast<int>(goals_.size());
    const int constraints = goalCount + static_cast<int>(pins_.size());
    affects_.assign(static_cast<std::size_t>(constraints) * count, 0);
    for (int c = 0; c < constraints; ++c) {
        const Constraint& k = c < goalCount ? goals_[c] : pins_[c - goalCount];
        for (int i = k.node; i >= 0; i = nodes_[i].parent) {
            if (i != k.node && nodes_[i].holdsFrame && c < goalCount) break;
            affects_[static_cast<std::size_t>(c) * count + i] = 1;
            if (c >= goalCount) nodes_[i].movesPins = true;
        }
    }

    jGoals_.resize(goalRows_, unknowns_);
    jPins_.resize(pinRows_, unknowns_);
    goalError_.resize(goalRows_);
    pinError_.resize(pinRows_);
    projectedError_.resize(goalRows_);
    step_.resize(unknowns_);
    pinStep_.resize(unknowns_);
    goalsSquare_.resize(goalRows_, goalRows_);
    solved_.resize(goalRows_);
    pinsSquare_.resize(pinRows_, pinRows_);
    pinsSolved_.resize(pinRows_, unknowns_);
    nullSpace_.resize(pinRows_ > 0 ? unknowns_ : 0, pinRows_ > 0 ? unknowns_ : 0);
    jProjected_.resize(goalRows_, unknowns_);
    blocked_.assign(unknowns_, 0);
}

void DlsSolver::forward() {
    for (Node& node : nodes_) {
        const bool fixed = node.parent < 0;
        const Node* p = fixed ? nullptr : &nodes_[node.parent];
        const Mat3d& parentLinear = fixed ? node.fixedLinear : p->linear;
        const Vec3d& parentPosition = fixed ? node.fixedPosition : p->position;
        const Quatd& parentFrame = fixed ? node.fixedFrame : p->frame;
        if (node.holdsFrame) {
            node.rotation = (parentFrame.conjugate() * node.heldFrame).normalized();
            if (limits_) node.rotation = limits_->clamp(node.joint, node.rotation);  // as near as its range allows
        }
        if (node.euler) {
            // R = rest * Rz(z) * Ry(y) * Rx(x): z turns about the rest frame's z, y about z's
            // result's y, x last.
            const Quatd z(Eigen::AngleAxisd(node.angles.z(), Vec3d::UnitZ()));
            const Quatd y(Eigen::AngleAxisd(node.angles.y(), Vec3d::UnitY()));
            const Quatd x(Eigen::AngleAxisd(node.angles.x(), Vec3d::UnitX()));
            const Quatd restFrame = parentFrame * node.rest;
            node.eulerAxes.col(2) = restFrame * Vec3d::UnitZ();
            node.eulerAxes.col(1) = (restFrame * z) * Vec3d::UnitY();
            node.eulerAxes.col(0) = (restFrame * z * y) * Vec3d::UnitX();
            node.rotation = node.rest * z * y * x;
        }
        node.position = parentPosition + parentLinear * node.translation;
        node.frame = (parentFrame * node.rotation).normalized();
        node.linear = parentLinear * node.rotation.toRotationMatrix() * node.scale.asDiagonal();
    }
}

double DlsSolver::goalError() {
    for (const Constraint& c : goals_) {
        const Node& node = nodes_[c.node];
        goalError_.segment<3>(c.row) = c.weight * (c.target - node.position);
        if (c.orientation)
            goalError_.segment<3>(c.row + 3) = (c.weight * c.orientationWeight * size_) *
                                               rotationVector(c.targetFrame * node.frame.conjugate());
    }
    return goalError_.squaredNorm();
}

double DlsSolver::pinError() {
    double farthest = 0;
    for (const Constraint& c : pins_) {
        const Vec3d e = c.target - nodes_[c.node].position;
        pinError_.segment<3>(c.row) = e;
        farthest = std::max(farthest, e.norm());
    }
    return farthest;
}

bool DlsSolver::goalsReached(double tolerance) const {
    for (const Constraint& c : goals_) {
        const Node& node = nodes_[c.node];
        if ((c.target - node.position).norm() > tolerance) return false;
        if (c.orientation && rotationVector(c.targetFrame * node.frame.conjugate()).norm() * size_ > tolerance)
            return false;
    }
    return true;
}

void DlsSolver::jacobian(const std::vector<Constraint>& constraints, int first, double weightScale, MatrixX& j) const {
    j.setZero();
    const int count = static_cast<int>(nodes_.size());
    for (std::size_t c = 0; c < constraints.size(); ++c) {
        const Constraint& k = constraints[c];
        const double w = k.weight * weightScale;
        const Vec3d& at = nodes_[k.node].position;
        const char* affects = &affects_[static_cast<std::size_t>(first + static_cast<int>(c)) * count];
        for (int i = k.node; i >= 0; i = nodes_[i].parent) {
            if (!affects[i]) break;
            const Node& node = nodes_[i];
            if (node.column >= 0 && !node.frozen && node.euler) {
                // Each angle turns about its own axis a: the constraint moves by a x (at - node).
                for (int e = 0; e < 3; ++e) {
                    if (blocked_[node.column + e]) continue;
                    const Vec3d a = node.eulerAxes.col(e);
                    j.block<3, 1>(k.row, node.column + e) = w * a.cross(at - node.position);
                    if (k.orientation) j.block<3, 1>(k.row + 3, node.column + e) = (w * k.orientationWeight * size_) * a;
                }
            } else if (node.column >= 0 && !node.frozen) {
                // A turn w about the node moves the constraint by w x (at - node).
                j.block<3, 3>(k.row, node.column) = -w * crossMatrix(at - node.position);
                if (k.orientation) j.block<3, 3>(k.row + 3, node.column) = (w * k.orientationWeight * size_) * Mat3d::Identity();
            }
            if (i == rootNode_ && rootColumn_ >= 0) j.block<3, 3>(k.row, rootColumn_) = w * Mat3d::Identity();
        }
    }
}

void DlsSolver::pinStep() {
    // The pins' least-squares step, lightly damped: X = (Jp Jp^T + e^2 I)^-1 Jp, step = X^T e.
    pinsSquare_.noalias() = jPins_ * jPins_.transpose();
    pinsSquare_.diagonal().array() += (kPinDamping * size_) * (kPinDamping * size_);
    pinsFactor_.compute(pinsSquare_);
    pinsSolved_ = jPins_;
    pinsFactor_.solveInPlace(pinsSolved_);
    pinStep_.noalias() = pinsSolved_.transpose() * pinError_;
}

double DlsSolver::restorePins(double tolerance, int steps) {
    double farthest = pinError();
    for (int k = 0; k < steps && pinRows_ > 0 && farthest > tolerance; ++k) {
        jacobian(pins_, static_cast<int>(goals_.size()), 1.0, jPins_);
        pinStep();
        step_ = pinStep_;
        apply();
        forward();
        farthest = pinError();
    }
    return farthest;
}

void DlsSolver::goalStep(double damping) {
    const MatrixX* j = &jGoals_;
    if (pinRows_ > 0) {
        pinStep();
        // The goals act within the pins' null space, N = I - X^T Jp, on what the pins' step leaves.
        nullSpace_.noalias() = -pinsSolved_.transpose() * jPins_;
        nullSpace_.diagonal().array() += 1.0;
        jProjected_.noalias() = jGoals_ * nullSpace_;
        projectedError_ = goalError_;
        projectedError_.noalias() -= jGoals_ * pinStep_;
        j = &jProjected_;
    } else {
        projectedError_ = goalError_;
        pinStep_.setZero();
    }
    goalsSquare_.noalias() = (*j) * j->transpose();
    goalsSquare_.diagonal().array() += damping * damping;
    goalsFactor_.compute(goalsSquare_);
    solved_ = projectedError_;
    goalsFactor_.solveInPlace(solved_);
    step_ = pinStep_;
    step_.noalias() += j->transpose() * solved_;
}

void DlsSolver::apply() {
    double turn = 0, shift = 0;
    for (const Node& node : nodes_)
        if (node.column >= 0) turn = std::max(turn, step_.segment<3>(node.column).norm());
    if (rootColumn_ >= 0) shift = step_.segment<3>(rootColumn_).norm();
    double scale = 1.0;
    if (turn > kMaxTurn) scale = kMaxTurn / turn;
    if (shift * scale > kMaxShift * size_) scale = kMaxShift * size_ / shift;
    for (Node& node : nodes_) {
        if (node.column < 0) continue;
        if (node.euler) {
            // Within the ranges: a bound on each angle.
            const Vec3d wanted = node.angles + scale * step_.segment<3>(node.column);
            node.angles = wanted.cwiseMax(node.lo).cwiseMin(node.hi);
            node.clamped = node.clamped || node.angles != wanted;
            continue;
        }
        const Quatd delta = rotationFromVector(scale * step_.segment<3>(node.column));
        const Quatd turned = (node.rotation * (node.frame.conjugate() * delta * node.frame)).normalized();
        node.rotation = limits_ ? limits_->clamp(node.joint, turned) : turned;
        node.clamped = node.clamped || std::abs(node.rotation.dot(turned)) < 1.0 - 1e-15;
    }
    if (rootColumn_ >= 0) nodes_[rootNode_].translation += scale * step_.segment<3>(rootColumn_);
}

bool DlsSolver::blockOutward() {
    bool any = false;
    for (const Node& node : nodes_) {
        if (!node.euler || node.frozen) continue;
        for (int e = 0; e < 3; ++e) {
            const int u = node.column + e;
            const double step = step_[u];
            const bool atLow = node.angles[e] <= node.lo[e] + 1e-12 && step < 0;
            const bool atHigh = node.angles[e] >= node.hi[e] - 1e-12 && step > 0;
            if (!blocked_[u] && (atLow || atHigh)) blocked_[u] = 1, any = true;
        }
    }
    return any;
}

void DlsSolver::save() {
    for (Node& node : nodes_) {
        node.saved = node.rotation;
        node.savedAngles = node.angles;
    }
    if (rootColumn_ >= 0) rootSaved_ = nodes_[rootNode_].translation;
}

void DlsSolver::restore() {
    for (Node& node : nodes_) {
        node.rotation = node.saved;
        node.angles = node.savedAngles;
    }
    if (rootColumn_ >= 0) nodes_[rootNode_].translation = rootSaved_;
}

const IkReport& DlsSolver::solve(const Skeleton& skeleton, const IkProblem& problem, Pose& pose, AffineList& world) {
    const auto start = std::chrono::steady_clock::now();
    setUp(skeleton, problem, pose, world);
    const double tolerance = problem.settings.tolerance;
    const int most = problem.settings.iterations > 0 ? problem.settings.iterations : findIkSolver("dls")->defaultIterations;
    forward();
    goalError();
    double pins = pinError();
    double error = merit();
    double damping = kStartDamping * size_;
    const double pinTolerance = kPinTolerance * size_;
    int iterations = 0;
    for (Node& node : nodes_) node.frozen = false;
    while (iterations < most && unknowns_ > 0 && !(goalsReached(tolerance) && pins <= pinTolerance)) {
        ++iterations;
        // The step, and again without the angles it would push past their bounds (those
        // held there), until none would.
        std::fill(blocked_.begin(), blocked_.end(), 0);
        for (int pass = 0; pass < kActiveSetPasses; ++pass) {
            jacobian(goals_, 0, 1.0, jGoals_);
            jacobian(pins_, static_cast<int>(goals_.size()), 1.0, jPins_);
            goalStep(damping);
            if (!blockOutward()) break;
        }
        save();
        for (Node& node : nodes_) node.clamped = false;
        apply();
        forward();
        const double triedPins = restorePins(pinTolerance, kPinSteps);
        goalError();
        const double tried = merit();
        if (tried < error && triedPins <= std::max(pins, pinTolerance)) {
            // Stalled: out of reach, or against the limits, with nothing left to gain.
            const bool stalled = error - tried <= 1e-14 * error;
            error = tried;
            pins = triedPins;
            damping = std::max(damping * 0.3, kLeastDamping * size_);
            if (stalled) break;
            continue;
        }
        restore();
        forward();
        goalError();
        pinError();
        // The pins could not be put back because a joint ran into its limit (a knee held
        // straight cannot help to hold a foot): it takes no further part. Else the step was
        // too bold: more damping.
        bool froze = false;
        if (triedPins > std::max(pins, pinTolerance))
            for (Node& node : nodes_)
                if (node.clamped && node.movesPins && !node.frozen) node.frozen = froze = true;
        if (froze) continue;
        damping *= 4.0;
        if (damping > kMostDamping * size_) break;
    }
    // The corrections, into the pose: rotation' = rotation * (loaded^-1 * solved).
    for (const Node& node : nodes_) {
        if (node.column < 0 && !node.holdsFrame) continue;
        const Quat correction = (node.loaded.conjugate() * node.rotation).normalized().cast<float>();
        Quat& q = pose[node.joint].rotation;
        q = (q * correction).normalized();
    }
    if (rootColumn_ >= 0) pose[nodes_[rootNode_].joint].translation = nodes_[rootNode_].translation.cast<float>();
    // World transforms below each top node (nodes are in depth-first order, so a top inside
    // another's subtree comes after it and is already done).
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        if (nodes_[i].parent >= 0) continue;
        bool done = false;
        for (std::size_t k = 0; k < i && !done; ++k)
            done = nodes_[k].parent < 0 && ranges_.contains(nodes_[k].joint, nodes_[i].joint);
        if (!done) ranges_.updateWorld(skeleton, pose, world, nodes_[i].joint);
    }

    report_.goals.resize(problem.goals.size());
    report_.iterations = iterations;
    report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t g = 0; g < problem.goals.size(); ++g) {
        const IkGoal& in = problem.goals[g];
        IkGoalReport& r = report_.goals[g];
        r.distance = (world[in.effector].translation() - in.target).norm();
        r.iterations = iterations;
        r.seconds = report_.seconds;
        r.reached = r.distance <= tolerance;
        if (in.orientation) {
            const double angle = rotationVector(toDouble(*in.orientation).normalized() *
                                                rotationOf(world[in.effector].linear().cast<double>()).conjugate())
                                     .norm();
            r.reached = r.reached && angle * size_ <= tolerance;
        }
    }
    return report_;
}

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeDlsSolver() { return std::make_unique<ik::DlsSolver>(); }
}  // namespace marionette
