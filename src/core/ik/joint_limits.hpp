// Joint limits: how far each joint may turn from its rest rotation, in one of two forms.
//
//  - Euler ranges: the sliders' XYZ Euler angles (R = Rz*Ry*Rx on top of the rest rotation,
//    core/pose/pose.hpp) each kept in [min, max]. A locked axis has min = max = 0.
//  - A swing cone plus a twist range: the rotation split into a twist about the bone (the
//    direction from the joint to its first child, or along its own bone for a leaf) and a
//    swing of that axis; the swing's angle at most `swing`, the twist within [min, max].
//
// Angles are kept in degrees, exactly as a .limits file gives them (core/io/limits/), so a
// file reads back to the same limits. Every iterative solver and the rotate gizmo pass each
// turn through clamp(); a joint without a limit turns freely.
#pragma once

#include <vector>

#include "core/ik/rotation_math.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

struct JointLimit {
    enum class Kind { None, Euler, SwingTwist };
    Kind kind = Kind::None;
    Vec3 minDegrees = Vec3::Zero(), maxDegrees = Vec3::Zero();  // Euler: per axis
    float swingDegrees = 180.0f;                                // SwingTwist: the cone's half angle
    float twistMinDegrees = -180.0f, twistMaxDegrees = 180.0f;   // SwingTwist: about the bone

    static JointLimit euler(const Vec3& minDegrees, const Vec3& maxDegrees);
    static JointLimit swingTwist(float swingDegrees, float twistMinDegrees, float twistMaxDegrees);
    bool limited() const { return kind != Kind::None; }
    friend bool operator==(const JointLimit&, const JointLimit&) = default;
};

class JointLimits {
public:
    JointLimits() = default;
    // No joint limited yet; one entry per joint of `skeleton`.
    explicit JointLimits(const Skeleton& skeleton);

    int size() const { return static_cast<int>(limits_.size()); }
    // True when no joint has a limit.
    bool empty() const;
    int limitedCount() const;
    const JointLimit& operator[](int joint) const { return limits_[joint]; }
    void set(int joint, const JointLimit& limit) { limits_[joint] = limit; }
    // The twist axis of a swing-twist limit, in the joint's rest-relative frame.
    const Vec3& twistAxis(int joint) const { return twistAxis_[joint]; }

    // A joint's local rotation moved into its range (unchanged when it is inside, or the
    // joint has no limit). Euler ranges clamp each angle of whichever of the rotation's two
    // Euler triples needs the smaller change.
    ik::Quatd clamp(int joint, const ik::Quatd& localRotation) const;
    Quat clamp(int joint, const Quat& localRotation) const;
    // How far a local rotation lies outside the joint's range, in degrees (0 inside).
    double excessDegrees(int joint, const Quat& localRotation) const;

    // For a joint with Euler ranges: the ranges in radians (false for any other joint), and
    // of a local rotation's Euler triples (on top of the rest rotation) the one nearest them,
    // not clamped. What damped least squares solves in for such a joint: its bounds are then
    // bounds on its unknowns.
    bool eulerRange(int joint, ik::Vec3d& lo, ik::Vec3d& hi) const;
    ik::Vec3d nearestEuler(int joint, const ik::Quatd& localRotation) const;
    const ik::Quatd& restRotation(int joint) const { return rest_[joint]; }
    // For a swing-twist limit: the twist of a local rotation about the bone (twistAxis), in
    // radians, as clamp() measures it against the twist range. What the viewer's arc shows.
    double twistRadians(int joint, const ik::Quatd& localRotation) const;

    friend bool operator==(const JointLimits& a, const JointLimits& b) { return a.limits_ == b.limits_; }

private:
    std::vector<JointLimit> limits_;
    std::vector<ik::Quatd> rest_;   // rest rotations: the limits apply on top of them
    std::vector<Vec3> twistAxis_;
};

}  // namespace marionette
