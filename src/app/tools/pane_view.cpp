#include "app/tools/pane_view.hpp"

#include <algorithm>
#include <cmath>

#include "core/scene/scene_bounds.hpp"

namespace marionette::app {

PaneView::PaneView(PaneSpec spec, ScreenRect rect, float pixelsPerUnit, int framebufferHeight,
                   const render::OrbitCamera& camera)
    : spec_(std::move(spec)), rect_(rect), fovY_(camera.fovY) {
    const int x = int(std::lround(rect.x0 * pixelsPerUnit));
    const int right = int(std::lround(rect.x1 * pixelsPerUnit));
    const int top = int(std::lround(rect.y0 * pixelsPerUnit));
    const int bottom = int(std::lround(rect.y1 * pixelsPerUnit));
    viewport_ = {x, framebufferHeight - bottom, std::max(1, right - x), std::max(1, bottom - top)};
    view_ = camera.view();
    projection_ = camera.projection(viewport_.aspect());
    inverseViewProjection_ = (projection_ * view_).inverse();
    eye_ = camera.eye();
}

std::string PaneView::label() const {
    const SkinningMethod* m = spec_.method;
    if (!m && spec_.scene) {
        for (const Instance& i : spec_.scene->instances) {
            if (!m) m = i.method;
            else if (m != i.method) {
                m = nullptr;
                break;
            }
        }
    }
    std::string text = m ? m->shortLabel : "each instance's method";
    // Pose-space correctives (view --psd, the Sculpt tool's examples) go over the method.
    if (spec_.scene)
        for (const Instance& i : spec_.scene->instances)
            if (i.correctives()) {
                text += " + PSD";
                break;
            }
    if (!spec_.caption.empty()) text += ", " + spec_.caption;
    return text;
}

std::optional<Vec2> PaneView::toScreen(const Vec3& world) const {
    const Eigen::Vector4f clip = projection_ * view_ * world.homogeneous();
    if (clip.w() <= 1e-7f) return std::nullopt;
    const float ndcX = clip.x() / clip.w(), ndcY = clip.y() / clip.w();
    return Vec2(rect_.x0 + (ndcX + 1.0f) * 0.5f * rect_.width(), rect_.y0 + (1.0f - ndcY) * 0.5f * rect_.height());
}

Ray PaneView::rayThrough(float x, float y) const {
    const float ndcX = 2.0f * (x - rect_.x0) / rect_.width() - 1.0f;
    const float ndcY = 1.0f - 2.0f * (y - rect_.y0) / rect_.height();
    const Eigen::Vector4f far = inverseViewProjection_ * Eigen::Vector4f(ndcX, ndcY, 1.0f, 1.0f);
    const Vec3 through = far.head<3>() / far.w();
    return {eye_, (through - eye_).normalized()};
}

float PaneView::worldPerScreenUnit(const Vec3& world) const {
    // Depth along the view direction, times the size of a unit at depth 1.
    const Vec3 inCamera = (view_ * world.homogeneous()).head<3>();
    const float depth = std::max(-inCamera.z(), 1e-6f);
    return depth * 2.0f * std::tan(0.5f * fovY_) / std::max(rect_.height(), 1e-6f);
}

std::vector<ScreenRect> paneRects(const ScreenRect& area, int n) {
    n = std::clamp(n, 1, 4);
    std::vector<ScreenRect> out;
    if (n == 4) {
        const float mx = 0.5f * (area.x0 + area.x1), my = 0.5f * (area.y0 + area.y1);
        out = {{area.x0, area.y0, mx, my}, {mx, area.y0, area.x1, my}, {area.x0, my, mx, area.y1}, {mx, my, area.x1, area.y1}};
        return out;
    }
    for (int i = 0; i < n; ++i)
        out.push_back({area.x0 + area.width() * float(i) / float(n), area.y0, area.x0 + area.width() * float(i + 1) / float(n),
                       area.y1});
    return out;
}

void frameScene(render::OrbitCamera& camera, const Scene& scene, float aspect) {
    camera.frame(scenePosedBounds(scene), aspect);
}

}  // namespace marionette::app
