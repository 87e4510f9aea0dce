// Picking vertices on screen, for a tool that makes mesh IK handles by clicking: the vertex
// nearest a click, and every vertex inside a dragged rectangle, among those the eye sees
// (no triangle between the eye and the vertex: an exact segment test against the mesh).
//
// The caller projects the vertices (its camera, its window coordinates) and hands the
// screen points in; this file knows no camera. A vertex behind the eye has no point.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette::meshik {

struct ScreenBox {
    Vec2 min, max;  // any two opposite corners make one (see boxThrough)
    bool contains(const Vec2& p) const {
        return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    }
};
ScreenBox boxThrough(const Vec2& a, const Vec2& b);

class VertexPicker {
public:
    // `positions` (world space) must outlive the picker; `screen` has one entry per vertex.
    VertexPicker(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                 std::vector<std::optional<Vec2>> screen, const Vec3& eye);

    // The seen vertex whose screen point is nearest `cursor`, within `radius`; -1 if none.
    int nearest(const Vec2& cursor, float radius) const;
    // Every seen vertex whose screen point is inside `box`, ascending.
    std::vector<int> inside(const ScreenBox& box) const;
    // True when no triangle (but the vertex's own) lies between the eye and the vertex.
    bool seen(int vertex) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

}  // namespace marionette::meshik
