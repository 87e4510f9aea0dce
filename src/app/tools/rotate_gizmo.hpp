// The rotate gizmo's geometry and drag arithmetic, apart from drawing and input so that it is
// tested without a window: three rings about a joint's axes (its own frame, or the world's)
// and a trackball inside them, sized to a constant number of window units on screen.
//
// A drag on a ring turns the joint about that ring's axis by the angle the cursor sweeps
// round the joint's place on screen (turning the cursor several times round turns the joint
// as many times). A drag on the trackball, or elsewhere on the limb, turns it freely: right
// about the view's up axis, down about its right axis, half a degree a window unit. While
// dragging, x, y and z constrain the turn to that axis (a second press of the same key
// switches between the joint's frame and the world's, as in Blender), and a typed number
// sets the angle exactly, in degrees ("-", ".", backspace; with no axis it turns about the
// view direction).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/tools/pane_view.hpp"

namespace marionette::app {

enum class GizmoFrame { Local, World };

// What a drag turns about: an axis of the gizmo's frame, the trackball, or the view direction.
enum class GizmoGrip { None, X, Y, Z, Trackball };

struct RotateGizmo {
    static constexpr float kScreenRadius = 70.0f;  // window units
    static constexpr float kGripTolerance = 7.0f;   // how near a ring a press grabs it

    Vec3 center = Vec3::Zero();  // world
    Mat3 axes = Mat3::Identity();  // columns x, y, z: unit world directions
    float radius = 1.0f;         // world units, kScreenRadius on screen

    // For a joint whose world frame (placement applied) is `jointWorld`: rings about its own
    // axes, or the world's.
    static RotateGizmo at(const PaneView& pane, const Affine& jointWorld, GizmoFrame frame);

    // The world points of ring `axis` (0, 1, 2), a closed loop of `samples` points.
    std::vector<Vec3> ring(int axis, int samples = 64) const;
    // What a press at window point (x, y) grabs: the nearest ring within kGripTolerance, else
    // the trackball inside the gizmo's circle, else nothing.
    GizmoGrip grip(const PaneView& pane, float x, float y) const;
};

// One drag of the gizmo, from press to release: the world rotation it asks for so far.
class GizmoDrag {
public:
    GizmoDrag() = default;
    // A press at `press` that grabbed `grip` of `gizmo`; `localAxes` the joint's own axes
    // (world directions, unit), `frame` the one the gizmo shows.
    GizmoDrag(const RotateGizmo& gizmo, GizmoGrip grip, GizmoFrame frame, const Vec2& press, const PaneView& pane,
              const Mat3& localAxes);

    bool active() const { return grip_ != GizmoGrip::None; }
    GizmoGrip grip() const { return grip_; }
    GizmoFrame frame() const { return frame_; }
    // The cursor moved to `at` (window coordinates).
    void moveTo(const Vec2& at, const PaneView& pane);
    // x, y or z pressed (axis 0, 1, 2): constrain to it; again: the other frame.
    void constrain(int axis);
    // A typed character ('0'..'9', '.', '-'); false when it is not one.
    bool type(char c);
    void backspace();
    std::optional<float> typedDegrees() const;

    // The world rotation about the gizmo's center this drag asks for.
    Quat rotation() const;
    // The axis it turns about now (world, unit): the constrained one, the view direction for a
    // typed angle without one, or the trackball's current axis.
    Vec3 axis() const;
    // For the status line: "X (local) 32.5 degrees", "free 12.0 degrees", "Z 90| degrees" while typing.
    std::string describe() const;

private:
    float sweep(const Vec2& from, const Vec2& to, const PaneView& pane) const;

    GizmoGrip grip_ = GizmoGrip::None;
    GizmoFrame frame_ = GizmoFrame::Local;
    Vec3 center_ = Vec3::Zero();
    Mat3 local_ = Mat3::Identity();   // the joint's own axes, world directions
    Vec3 toEye_ = Vec3::UnitZ(), right_ = Vec3::UnitX(), up_ = Vec3::UnitY();
    Vec2 press_ = Vec2::Zero(), last_ = Vec2::Zero();
    float angle_ = 0.0f;  // radians swept about the constrained axis
    std::string typed_;
};

// A joint's Euler range drawn on its gizmo: the arc that a point of the gizmo's radius sweeps
// about the angle's (world) axis as the angle runs from its low bound to its high bound, and
// where the point is now. `reference` is the direction (perpendicular to `axis`, unit) the
// point has at the angle's current value `now`; angles in radians.
struct LimitArc {
    std::vector<Vec3> points;  // from the low bound to the high bound
    Vec3 now = Vec3::Zero();
};
LimitArc limitArc(const Vec3& center, float radius, const Vec3& axis, const Vec3& reference, float now, float lo,
                  float hi, int samples = 48);

// A swing cone drawn on its gizmo: the rim where the cone of half angle `halfAngle` (radians)
// about the rest bone direction `axis` (world, unit) meets the sphere of `radius` about the
// joint, a closed loop of `samples` points. The bone may point anywhere inside it.
std::vector<Vec3> swingConeRim(const Vec3& center, float radius, const Vec3& axis, float halfAngle, int samples = 64);

}  // namespace marionette::app
