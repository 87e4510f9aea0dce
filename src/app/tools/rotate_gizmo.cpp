#include "app/tools/rotate_gizmo.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace marionette::app {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kTrackballRadiansPerUnit = 0.5f * kPi / 180.0f;

int axisIndex(GizmoGrip g) { return g == GizmoGrip::X ? 0 : g == GizmoGrip::Y ? 1 : g == GizmoGrip::Z ? 2 : -1; }

// Distance from p to the segment a-b.
float toSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const float t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f) : 0.0f;
    return (a + t * ab - p).norm();
}

}  // namespace

RotateGizmo RotateGizmo::at(const PaneView& pane, const Affine& jointWorld, GizmoFrame frame) {
    RotateGizmo g;
    g.center = jointWorld.translation();
    if (frame == GizmoFrame::Local) {
        for (int c = 0; c < 3; ++c) {
            const Vec3 axis = jointWorld.linear().col(c);
            g.axes.col(c) = axis.norm() > 0 ? Vec3(axis.normalized()) : Vec3(Mat3::Identity().col(c));
        }
    }
    g.radius = kScreenRadius * pane.worldPerScreenUnit(g.center);
    return g;
}

std::vector<Vec3> RotateGizmo::ring(int axis, int samples) const {
    const Vec3 u = axes.col((axis + 1) % 3), v = axes.col((axis + 2) % 3);
    std::vector<Vec3> points(samples);
    for (int k = 0; k < samples; ++k) {
        const float a = 2.0f * kPi * float(k) / float(samples);
        points[k] = center + radius * (std::cos(a) * u + std::sin(a) * v);
    }
    return points;
}

GizmoGrip RotateGizmo::grip(const PaneView& pane, float x, float y) const {
    const Vec2 p(x, y);
    float nearest = kGripTolerance;
    GizmoGrip best = GizmoGrip::None;
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<Vec3> points = ring(axis);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto a = pane.toScreen(points[k]), b = pane.toScreen(points[(k + 1) % points.size()]);
            if (!a || !b) continue;
            const float d = toSegment(p, *a, *b);
            if (d < nearest) {
                nearest = d;
                best = axis == 0 ? GizmoGrip::X : axis == 1 ? GizmoGrip::Y : GizmoGrip::Z;
            }
        }
    }
    if (best != GizmoGrip::None) return best;
    const auto c = pane.toScreen(center);
    if (c && (p - *c).norm() < kScreenRadius) return GizmoGrip::Trackball;
    return GizmoGrip::None;
}

GizmoDrag::GizmoDrag(const RotateGizmo& gizmo, GizmoGrip grip, GizmoFrame frame, const Vec2& press,
                     const PaneView& pane, const Mat3& localAxes)
    : grip_(grip), frame_(frame), center_(gizmo.center), local_(localAxes), press_(press), last_(press) {
    const Mat4& view = pane.view();
    right_ = view.block<1, 3>(0, 0).transpose().normalized();
    up_ = view.block<1, 3>(1, 0).transpose().normalized();
    toEye_ = view.block<1, 3>(2, 0).transpose().normalized();
}

float GizmoDrag::sweep(const Vec2& from, const Vec2& to, const PaneView& pane) const {
    const auto c = pane.toScreen(center_);
    if (!c) return 0.0f;
    // Window y points down: flip it so a counterclockwise sweep is positive.
    const Vec2 a(from.x() - c->x(), c->y() - from.y()), b(to.x() - c->x(), c->y() - to.y());
    if (a.squaredNorm() < 1e-6f || b.squaredNorm() < 1e-6f) return 0.0f;
    const float screen = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    // A turn about an axis that points at the eye looks counterclockwise.
    return axis().dot(toEye_) >= 0 ? screen : -screen;
}

void GizmoDrag::moveTo(const Vec2& at, const PaneView& pane) {
    if (axisIndex(grip_) >= 0) angle_ += sweep(last_, at, pane);
    last_ = at;
}

void GizmoDrag::constrain(int axis) {
    const GizmoGrip g = axis == 0 ? GizmoGrip::X : axis == 1 ? GizmoGrip::Y : GizmoGrip::Z;
    if (g == grip_) {
        frame_ = frame_ == GizmoFrame::Local ? GizmoFrame::World : GizmoFrame::Local;
    } else {
        grip_ = g;
    }
    // From here the angle is the sweep about the new axis, counted from the press.
    angle_ = 0.0f;
    last_ = press_;
}

bool GizmoDrag::type(char c) {
    if (c == '-') {
        if (!typed_.empty() && typed_[0] == '-') typed_.erase(0, 1);
        else typed_.insert(0, 1, '-');
        return true;
    }
    if (c == '.' && typed_.find('.') == std::string::npos) {
        typed_ += '.';
        return true;
    }
    if (c >= '0' && c <= '9') {
        typed_ += c;
        return true;
    }
    return false;
}

void GizmoDrag::backspace() {
    if (!typed_.empty()) typed_.pop_back();
}

std::optional<float> GizmoDrag::typedDegrees() const {
    std::string digits = typed_;
    if (!digits.empty() && digits[0] == '-') digits.erase(0, 1);
    if (digits.empty() || digits == ".") return std::nullopt;
    const float v = std::strtof(digits.c_str(), nullptr);
    return typed_[0] == '-' ? -v : v;
}

Vec3 GizmoDrag::axis() const {
    const int a = axisIndex(grip_);
    if (a >= 0) return frame_ == GizmoFrame::Local ? Vec3(local_.col(a)) : Vec3(Mat3::Identity().col(a));
    if (typedDegrees()) return toEye_;
    const Vec2 d = last_ - press_;
    const Vec3 w = up_ * d.x() + right_ * d.y();
    return w.norm() > 0 ? Vec3(w.normalized()) : toEye_;
}

Quat GizmoDrag::rotation() const {
    if (const auto typed = typedDegrees()) return Quat(Eigen::AngleAxisf(*typed * kPi / 180.0f, axis()));
    if (axisIndex(grip_) >= 0) return Quat(Eigen::AngleAxisf(angle_, axis()));
    const float angle = (last_ - press_).norm() * kTrackballRadiansPerUnit;
    return Quat(Eigen::AngleAxisf(angle, axis()));
}

std::string GizmoDrag::describe() const {
    const int a = axisIndex(grip_);
    const std::string what = a >= 0 ? std::string(1, char('X' + a)) + (frame_ == GizmoFrame::Local ? " (local)" : " (world)")
                             : typedDegrees() ? std::string("view axis")
                                              : std::string("free");
    char angle[48];
    if (!typed_.empty()) std::snprintf(angle, sizeof angle, " %s| degrees", typed_.c_str());
    else if (a >= 0) std::snprintf(angle, sizeof angle, " %.1f degrees", angle_ * 180.0f / kPi);
    else std::snprintf(angle, sizeof angle, " %.1f degrees", Eigen::AngleAxisf(rotation()).angle() * 180.0f / kPi);
    return what + angle;
}

LimitArc limitArc(const Vec3& center, float radius, const Vec3& axis, const Vec3& reference, float now, float lo,
                  float hi, int samples) {
    LimitArc arc;
    arc.now = center + radius * reference;
    arc.points.reserve(samples + 1);
    for (int k = 0; k <= samples; ++k) {
        const float angle = lo + (hi - lo) * float(k) / float(samples);
        arc.points.push_back(center + radius * (Eigen::AngleAxisf(angle - now, axis) * reference));
    }
    return arc;
}

std::vector<Vec3> swingConeRim(const Vec3& center, float radius, const Vec3& axis, float halfAngle, int samples) {
    // Two directions across the axis; the rim is the circle at the cone's angle from it.
    const Vec3 helper = std::abs(axis.x()) < 0.9f ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 u = axis.cross(helper).normalized(), w = axis.cross(u);
    const Vec3 along = radius * std::cos(halfAngle) * axis;
    const float across = radius * std::sin(halfAngle);
    std::vector<Vec3> rim;
    rim.reserve(samples);
    for (int k = 0; k < samples; ++k) {
        const float phi = 2.0f * kPi * float(k) / float(samples);
        rim.push_back(center + along + across * (std::cos(phi) * u + std::sin(phi) * w));
    }
    return rim;
}

}  // namespace marionette::app
