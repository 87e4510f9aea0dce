// A 3D pane of the viewer as a tool sees it: which scene it shows and with which skinning
// method, where it is on screen, and the camera's matrices for it, with the projections
// between the two (world to screen for overlays and gizmos, screen to a world ray for
// picking). No GL: the math is tested without a window.
//
// Screen coordinates are the window's (ImGui's and the mouse events'): x right, y down, in
// window units. The viewport is the same rectangle in framebuffer pixels (origin bottom
// left, as glViewport wants), which differ on high-DPI screens.
#pragma once

#include <optional>
#include <string>

#include "core/math.hpp"
#include "core/scene/scene.hpp"
#include "render/camera.hpp"

namespace marionette::app {

// What a pane shows, as the tools lay the panes out (Tool::layoutPanes).
struct PaneSpec {
    const Scene* scene = nullptr;
    // Drawn with this method instead of each instance's own; nullptr: each instance's.
    const SkinningMethod* method = nullptr;
    // Said after the method in the pane's corner, e.g. "automatic weights"; may be empty.
    std::string caption;
};

struct ScreenRect {
    float x0 = 0, y0 = 0, x1 = 1, y1 = 1;  // window coordinates, (x0, y0) the top left
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct Ray {
    Vec3 origin;
    Vec3 direction;  // unit
    Vec3 at(float t) const { return origin + t * direction; }
};

class PaneView {
public:
    // pixelsPerUnit: framebuffer pixels per window unit; framebufferHeight in pixels.
    PaneView(PaneSpec spec, ScreenRect rect, float pixelsPerUnit, int framebufferHeight,
             const render::OrbitCamera& camera);

    const PaneSpec& spec() const { return spec_; }
    const Scene& scene() const { return *spec_.scene; }
    // The method `instance` of this pane's scene is drawn with.
    const SkinningMethod& methodFor(const Instance& instance) const {
        return spec_.method ? *spec_.method : *instance.method;
    }
    // "LBS", "DQS, automatic weights", "LBS + PSD": what the pane's corner says. The method
    // is the override, or that of the scene's first instance when all instances agree;
    // " + PSD" when an instance has pose-space correctives.
    std::string label() const;

    const ScreenRect& rect() const { return rect_; }
    const render::Viewport& viewport() const { return viewport_; }
    float aspect() const { return viewport_.aspect(); }
    const Mat4& view() const { return view_; }
    const Mat4& projection() const { return projection_; }
    Vec3 eye() const { return eye_; }

    // Where a world point appears, in window coordinates; nothing when it is behind the eye
    // (or on its plane). The point may be outside the pane.
    std::optional<Vec2> toScreen(const Vec3& world) const;
    // The ray from the eye through a window point (inside the pane or not).
    Ray rayThrough(float x, float y) const;
    // World units one window unit spans at `world`'s depth: to size a gizmo in pixels.
    float worldPerScreenUnit(const Vec3& world) const;

private:
    PaneSpec spec_;
    ScreenRect rect_;
    render::Viewport viewport_;
    Mat4 view_, projection_, inverseViewProjection_;
    Vec3 eye_;
    float fovY_;
};

// The rectangles of n panes (1..4) in `area`: one, two or three side by side, four in a grid.
std::vector<ScreenRect> paneRects(const ScreenRect& area, int n);

// Aims `camera` at the scene's posed bounds from far enough to see all of it in a pane of
// `aspect`; keeps yaw and pitch.
void frameScene(render::OrbitCamera& camera, const Scene& scene, float aspect);

}  // namespace marionette::app
