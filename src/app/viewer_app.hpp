// The viewer: a frame loop, the document, and a list of tools. Each frame it hands the
// queued input to the tools (then to the camera), lets the tools lay out the 3D panes and
// draw their panels, menus and overlays, draws each pane with the renderer, and puts ImGui
// on top. Its own part is small: the files (open, load and save a pose, save a bitmap),
// undo and redo, quitting (one path, asking first when something is not saved), the Help
// window (every tool's keys from one table), and the status line.
//
// Input arrives through GLFW callbacks, is queued, and is handled once a frame after ImGui
// has decided whether it wants it (a key typed into a field, or a drag that starts over a
// panel, never reaches the tools or the 3D view).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document/document.hpp"
#include "app/file_dialog.hpp"
#include "app/gl_window.hpp"
#include "app/imgui_layer.hpp"
#include "app/status_line.hpp"
#include "app/tools/tool.hpp"
#include "app/ui_probe.hpp"
#include "app/viewer.hpp"
#include "app/viewer_keys.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/view_options.hpp"

namespace marionette::app {

class ViewerApp {
public:
    ViewerApp(CharacterPtr character, const ViewerOptions& options);
    ~ViewerApp();
    void run();

private:
    // Something that would throw away unsaved changes, held until the user answers.
    struct Deferred {
        enum Kind { Quit, OpenModel } kind;
        AssetSpec source;
        std::string path;  // what the user typed, to offer again if the model fails to load
    };

    // ---- the frame loop (viewer_app.cpp) ----
    static ViewerApp& from(struct GLFWwindow* w);
    void installCallbacks();
    void frame();
    void handleInput();
    bool routeToTools(const InputEvent& e);
    void perform(ViewerAction action);
    void escape();
    void layoutPanes();
    ScreenRect sceneArea() const;  // where the panes go, window coordinates
    void drawScene();
    void drawOverlays();
    ToolContext context();
    std::vector<Tool*> toolPointers() const;

    // ---- the viewer's own UI and actions (viewer_ui.cpp) ----
    void drawMenuBar();
    void drawSidePanel();
    void drawToolWindows();
    void drawHelpWindow();
    void drawStatusBar();
    void drawDialogs();
    void drawPaneLabels();
    void requestQuit();
    void requestOpenModel(const std::string& path);
    void doDeferred(const Deferred& d);
    void onFileChosen(const std::string& path);
    void onFileDropped(const std::string& path);
    void saveBitmap(const std::string& path);
    void undo();
    void redo();
    void recordProbeState();
    void updateTitle();

    GlWindow window_;
    Document doc_;
    ViewerOptions options_;
    render::OrbitCamera camera_;
    render::ViewOptions view_;
    UiProbe probe_;
    StatusLine status_;
    std::vector<std::unique_ptr<Tool>> tools_;
    std::vector<BoundKey> keys_;  // the viewer's and every tool's, in that order
    std::vector<PaneView> panes_;  // as last laid out: what the user sees
    std::map<const Tool*, float> sectionHeights_;  // each side-panel section's height last frame

    FileDialog fileDialog_;
    std::optional<Deferred> confirm_;    // the unsaved-changes question is open
    std::optional<Deferred> afterSave_;  // what to do once the pose the user chose to save is saved
    bool confirmJustRequested_ = false;
    bool helpOpen_ = false;
    std::string pendingBitmap_;  // saved from the next frame's 3D view
    std::vector<std::string> droppedFiles_;
    std::string lastTitle_;
    float menuHeight_ = 0;    // window units, measured each frame
    float panelWidth_ = 330;
    bool quit_ = false;

    std::vector<InputEvent> events_;  // as they came; handled in handleInput()
    Tool* capture_ = nullptr;         // the tool that took a press gets the events to its release
    int captureButton_ = -1;
    int dragButton_ = -1;             // the GLFW button dragging the camera, -1 when none
    double dragX_ = 0, dragY_ = 0;    // where the cursor was at the last drag step
    double cursorX_ = 0, cursorY_ = 0;  // the cursor as the events so far have moved it
    int pressMods_ = 0;               // modifiers at the last mouse press
    int framesToDraw_ = 3;            // ImGui needs a frame or two after an event to settle

    // Last: needs the GL context, and ImGui's GLFW backend must be installed after our callbacks.
    std::optional<ImGuiLayer> imgui_;
    std::optional<render::Renderer> renderer_;
};

}  // namespace marionette::app
