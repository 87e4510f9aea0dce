#include "core/meshik/vertex_picking.hpp"

#include <algorithm>
#include <memory>

#include "core/weights/occlusion_bvh.hpp"

namespace marionette::meshik {

ScreenBox boxThrough(const Vec2& a, const Vec2& b) { return {a.cwiseMin(b), a.cwiseMax(b)}; }

struct VertexPicker::Impl {
    Impl(const std::vector<Vec3>& p, const std::vector<Triangle>& t, std::vector<std::optional<Vec2>> s, const Vec3& e)
        : positions(p), screen(std::move(s)), eye(e), bvh(p, t) {}
    const std::vector<Vec3>& positions;
    std::vector<std::optional<Vec2>> screen;
    Vec3 eye;
    OcclusionBvh bvh;
};

VertexPicker::VertexPicker(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                           std::vector<std::optional<Vec2>> screen, const Vec3& eye)
    : impl_(std::make_shared<Impl>(positions, triangles, std::move(screen), eye)) {}

bool VertexPicker::seen(int vertex) const {
    return impl_->screen[vertex].has_value() &&
           !impl_->bvh.segmentHits(impl_->eye, impl_->positions[vertex], static_cast<std::uint32_t>(vertex));
}

int VertexPicker::nearest(const Vec2& cursor, float radius) const {
    // The candidates within the radius, nearest first; the first one seen wins (a hidden
    // vertex right under the cursor does not hide a seen one a pixel further).
    std::vector<std::pair<float, int>> near;
    for (int v = 0; v < static_cast<int>(impl_->screen.size()); ++v) {
        const auto& s = impl_->screen[v];
        if (!s) continue;
        const float d = (*s - cursor).squaredNorm();
        if (d <= radius * radius) near.emplace_back(d, v);
    }
    std::sort(near.begin(), near.end());
    for (const auto& [d, v] : near)
        if (seen(v)) return v;
    return -1;
}

std::vector<int> VertexPicker::inside(const ScreenBox& box) const {
    std::vector<int> out;
    for (int v = 0; v < static_cast<int>(impl_->screen.size()); ++v)
        if (impl_->screen[v] && box.contains(*impl_->screen[v]) && seen(v)) out.push_back(v);
    return out;
}

}  // namespace marionette::meshik
