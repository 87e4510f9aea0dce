// A viewer tool: one self-contained feature of the viewer (the joint list and sliders, the
// weight views, the split view, the display options; later IK, a timeline, an outliner, a
// sculpt brush, a metrics panel), in the spirit of Dear ImGui's ExampleAppConsole: it owns
// its state, is opened by a bool, and knows nothing of the other tools. It reaches the rest
// of the viewer only through the ToolContext it is handed: the document (every edit goes
// through Document::perform, so it can be undone), the view options, the camera, the panes.
//
// A new tool is one file in tools/ defining `std::unique_ptr<Tool> makeXTool()` and one line
// in tools/tool_list.cpp. Every hook has a default that does nothing; override what you need.
//
// Each frame the viewer calls, in tool-list order:
//   onInput / onKey   for each event, until one consumes it (then the camera, then nothing)
//   update            background work, playback
//   layoutPanes       what the 3D panes show
//   drawMenu          inside each menu of the menu bar
//   drawPanel         its side-panel section or its own window, while `open`
//   drawOverlay       2D over each 3D pane (ImGui's background draw list, clipped to it)
//   draw3D            GL, after the renderer drew each pane
#pragma once

#include <span>
#include <vector>

#include "app/document/document.hpp"
#include "app/status_line.hpp"
#include "app/tools/input_event.hpp"
#include "app/tools/keys.hpp"
#include "app/tools/pane_view.hpp"
#include "app/ui_probe.hpp"
#include "render/camera.hpp"
#include "render/view_options.hpp"

struct ImDrawList;

namespace marionette::app {

// What the viewer lends a tool for the length of one call.
struct ToolContext {
    Document& document;
    render::ViewOptions& view;     // what every pane shows (mesh, skeleton, colors, ...)
    render::OrbitCamera& camera;   // shared by every pane
    std::span<const PaneView> panes;  // as on screen: as last laid out
    UiProbe& probe;                // the test hook (ui_probe.hpp): name widgets, report state
    StatusLine& status;            // messages at the bottom of the window
    // The GLFW_MOD_* held at the last mouse press. A click's modifiers, as ImGui reports the
    // click a frame later, when a quick ctrl-click may have let go of ctrl already.
    int pressMods = 0;
    // In a side-panel section's drawPanel: the height the sections after it took last frame
    // (headers, and contents where open), so a tool can size a list to the space left.
    float spaceBelow = 0;

    // The pane under a window point, or nullptr.
    const PaneView* paneAt(double x, double y) const;
    // Frames the document's scene in the first pane's aspect.
    void frameScene() const;
};

// 2D drawing over one 3D pane, in window coordinates, with helpers that take world points.
class Overlay {
public:
    Overlay(ImDrawList* list, const PaneView& pane) : list_(list), pane_(pane) {}
    ImDrawList* drawList() const { return list_; }  // ImGui's own, for anything else
    const PaneView& pane() const { return pane_; }

    // Colors are ImU32 (IM_COL32(r, g, b, a)); sizes in window units. Points behind the
    // eye are skipped (a segment with an end behind it is not drawn).
    void line(const Vec3& a, const Vec3& b, unsigned color, float thickness = 1.5f) const;
    void polyline(std::span<const Vec3> points, unsigned color, bool closed = false, float thickness = 1.5f) const;
    void dot(const Vec3& p, float radius, unsigned color) const;
    void ring(const Vec3& p, float radius, unsigned color, float thickness = 1.5f) const;
    void text(const Vec3& p, const char* text, unsigned color) const;

private:
    ImDrawList* list_;
    const PaneView& pane_;
};

// The menus of the menu bar, in its order. A tool adds items to any of them.
enum class Menu { File, Edit, View, Skinning, Weights, Tools, Help };

// Where a tool's panel goes.
enum class PanelPlace {
    None,       // no panel (menu items, keys, overlays only)
    SidePanel,  // a collapsing section of the side panel, headed with the tool's name
    Window,     // a window of its own, with the tool's name as title and a close box
};

class Tool {
public:
    virtual ~Tool() = default;

    // The section's header, the window's title, the Tools menu's item, Help's key group.
    virtual const char* name() const = 0;
    virtual PanelPlace panelPlace() const { return PanelPlace::SidePanel; }
    // A side-panel section starts expanded.
    virtual bool startsExpanded() const { return false; }

    // Whether its panel is shown (the Tools menu toggles it; a window's close box clears
    // it). Only the panel depends on it: a tool checks `open` itself in other hooks if
    // they should stop too.
    bool open = true;
    // Set to have the viewer expand the section (or focus the window) on the next frame.
    bool reveal = false;

    // The panel's content (inside the section or the window).
    virtual void drawPanel(ToolContext&) {}
    // Items for `menu`, drawn inside it (between ImGui::BeginMenu and EndMenu).
    virtual void drawMenu(ToolContext&, Menu) {}

    // Its keyboard shortcuts; a press of one calls onKey with its action.
    virtual std::span<const KeyBinding> keys() const { return {}; }
    virtual void onKey(ToolContext&, int /*action*/) {}
    // Every key and mouse event that ImGui does not want (a field being typed in, a drag
    // over a panel), before the key tables and the camera see it. Return true to consume
    // it. A tool that consumes a button press receives every event until that button's
    // release first (a gizmo drag that strays over a panel still ends in the gizmo).
    virtual bool onInput(ToolContext&, const InputEvent&) { return false; }

    // Once a frame, after input.
    virtual void update(ToolContext&) {}
    // True while the tool needs frames without input (progress, playback).
    virtual bool busy() const { return false; }

    // What the 3D panes show. `panes` starts as one pane of the document's scene; a tool
    // may split or replace panes (at most 4 are shown).
    virtual void layoutPanes(ToolContext&, std::vector<PaneSpec>& panes) { (void)panes; }

    // 2D over a pane: markers, gizmo handles, outlines.
    virtual void drawOverlay(ToolContext&, const Overlay&) {}
    // Real geometry in a pane: called after the renderer drew it, with the pane's viewport
    // and scissor set, its depth buffer as the scene left it, and the GL context current.
    virtual void draw3D(ToolContext&, const PaneView&) {}
};

}  // namespace marionette::app
