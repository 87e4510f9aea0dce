#include "app/tools/tool.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace marionette::app {

const PaneView* ToolContext::paneAt(double x, double y) const {
    for (const PaneView& p : panes)
        if (p.rect().contains(float(x), float(y))) return &p;
    return nullptr;
}

void ToolContext::frameScene() const {
    app::frameScene(camera, document.scene(), panes.empty() ? 1.0f : panes.front().aspect());
}

// ---- Overlay ------------------------------------------------------------------------------

namespace {
ImVec2 im(const Vec2& p) { return ImVec2(p.x(), p.y()); }
}  // namespace

void Overlay::line(const Vec3& a, const Vec3& b, unsigned color, float thickness) const {
    const auto pa = pane_.toScreen(a), pb = pane_.toScreen(b);
    if (pa && pb) list_->AddLine(im(*pa), im(*pb), color, thickness);
}

void Overlay::polyline(std::span<const Vec3> points, unsigned color, bool closed, float thickness) const {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) line(points[i], points[i + 1], color, thickness);
    if (closed && points.size() > 2) line(points.back(), points.front(), color, thickness);
}

void Overlay::dot(const Vec3& p, float radius, unsigned color) const {
    if (const auto s = pane_.toScreen(p)) list_->AddCircleFilled(im(*s), radius, color);
}

void Overlay::ring(const Vec3& p, float radius, unsigned color, float thickness) const {
    if (const auto s = pane_.toScreen(p)) list_->AddCircle(im(*s), radius, color, 0, thickness);
}

void Overlay::text(const Vec3& p, const char* text, unsigned color) const {
    if (const auto s = pane_.toScreen(p)) list_->AddText(im(*s), color, text);
}

// ---- keys ---------------------------------------------------------------------------------

bool keyMatches(const KeyBinding& binding, int key, int mods) {
    const int held = mods & (GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER);
    return binding.key == key && binding.mods == held;
}

std::vector<BoundKey> allKeys(std::span<const KeyBinding> viewerKeys, std::span<Tool* const> tools) {
    std::vector<BoundKey> out;
    for (const KeyBinding& k : viewerKeys) out.push_back({&k, nullptr, "Viewer"});
    for (Tool* t : tools)
        for (const KeyBinding& k : t->keys()) out.push_back({&k, t, t->name()});
    return out;
}

std::optional<BoundKey> findKey(std::span<const BoundKey> keys, int key, int mods) {
    for (const BoundKey& k : keys)
        if (keyMatches(*k.binding, key, mods)) return k;
    return std::nullopt;
}

}  // namespace marionette::app
