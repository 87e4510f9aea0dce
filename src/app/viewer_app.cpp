#include "app/viewer_app.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ClosePopupsExceptModals: Esc closes an open menu

#include <cmath>

#include "app/tools/tool_list.hpp"

namespace marionette::app {

void runViewer(CharacterPtr character, const ViewerOptions& options) {
    ViewerApp app(std::move(character), options);
    app.run();
}

ViewerApp::ViewerApp(CharacterPtr character, const ViewerOptions& options)
    : window_(options.width, options.height, "Marionette"),
      doc_(std::move(character), options.sourceLabel, options.clip),
      options_(options),
      tools_(makeTools()) {
    const std::vector<Tool*> tools = toolPointers();
    keys_ = allKeys(viewerKeys(), tools);
    installCallbacks();
    imgui_.emplace(window_.handle());
    renderer_.emplace();
    camera_.pitch = 0.25f;
    camera_.yaw = 0.5f;
    layoutPanes();
    context().frameScene();
    doc_.setTime(options.time);
    if (!options.posePath.empty()) {
        if (auto error = doc_.loadPose(0, options.posePath)) status_.error(*error);
        else status_.info("loaded pose " + options.posePath);
    }
}

ViewerApp::~ViewerApp() = default;

std::vector<Tool*> ViewerApp::toolPointers() const {
    std::vector<Tool*> out;
    for (const auto& t : tools_) out.push_back(t.get());
    return out;
}

ToolContext ViewerApp::context() {
    return ToolContext{doc_, view_, camera_, panes_, probe_, status_, pressMods_};
}

// ---- input ---------------------------------------------------------------------------

ViewerApp& ViewerApp::from(GLFWwindow* w) { return *static_cast<ViewerApp*>(glfwGetWindowUserPointer(w)); }

void ViewerApp::installCallbacks() {
    GLFWwindow* w = window_.handle();
    glfwSetWindowUserPointer(w, this);
    glfwSetKeyCallback(w, [](GLFWwindow* w, int key, int, int action, int mods) {
        ViewerApp& app = from(w);
        if (action == GLFW_PRESS && app.imgui_) app.imgui_->notePress(key);
        if (action != GLFW_RELEASE) app.events_.push_back({InputEvent::Key, key, mods, true, app.cursorX_, app.cursorY_});
        app.framesToDraw_ = 3;
    });
    glfwSetCharCallback(w, [](GLFWwindow* w, unsigned) { from(w).framesToDraw_ = 3; });
    // A press is placed where the last motion event put the cursor, not where glfwGetCursorPos
    // says it is now (on X11 that asks the server, which may be several events ahead).
    glfwGetCursorPos(w, &cursorX_, &cursorY_);
    glfwSetMouseButtonCallback(w, [](GLFWwindow* w, int button, int action, int mods) {
        ViewerApp& app = from(w);
        app.events_.push_back({InputEvent::Button, button, mods, action == GLFW_PRESS, app.cursorX_, app.cursorY_});
        app.framesToDraw_ = 3;
    });
    glfwSetCursorPosCallback(w, [](GLFWwindow* w, double x, double y) {
        ViewerApp& app = from(w);
        app.cursorX_ = x;
        app.cursorY_ = y;
        app.events_.push_back({InputEvent::Move, 0, 0, false, x, y});
        app.framesToDraw_ = 3;
    });
    glfwSetScrollCallback(w, [](GLFWwindow* w, double, double dy) {
        ViewerApp& app = from(w);
        app.events_.push_back({InputEvent::Scroll, 0, 0, false, 0, dy});
        app.framesToDraw_ = 3;
    });
    glfwSetDropCallback(w, [](GLFWwindow* w, int count, const char** paths) {
        for (int i = 0; i < count; ++i) from(w).droppedFiles_.emplace_back(paths[i]);
        from(w).framesToDraw_ = 3;
    });
    glfwSetWindowCloseCallback(w, [](GLFWwindow* w) {
        glfwSetWindowShouldClose(w, GLFW_FALSE);  // requestQuit decides, after asking if need be
        from(w).requestQuit();
        from(w).framesToDraw_ = 3;
    });
    glfwSetWindowRefreshCallback(w, [](GLFWwindow* w) { from(w).framesToDraw_ = 3; });
    glfwSetFramebufferSizeCallback(w, [](GLFWwindow* w, int, int) { from(w).framesToDraw_ = 3; });
}

// The tool holding the mouse first, then each tool in list order; true when one consumed it.
bool ViewerApp::routeToTools(const InputEvent& e) {
    ToolContext ctx = context();
    if (capture_ && capture_->onInput(ctx, e)) return true;
    for (const auto& t : tools_) {
        if (t.get() == capture_) continue;
        if (t->onInput(ctx, e)) {
            if (e.kind == InputEvent::Button && e.pressed && !capture_) {
                capture_ = t.get();
                captureButton_ = e.code;
            }
            return true;
        }
    }
    return false;
}

void ViewerApp::handleInput() {
    const ImGuiIO& io = ImGui::GetIO();
    // A modal dialog (file browser, unsaved-changes question) owns the keyboard and mouse.
    const bool modal = fileDialog_.isOpen() || confirm_.has_value();
    // Mouse deltas are in window units; the camera's pan wants framebuffer pixels.
    int fbw = 1, fbh = 1, ww = 1, wh = 1;
    window_.framebufferSize(fbw, fbh);
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    const float scale = ww > 0 ? float(fbw) / float(ww) : 1.0f;
    const render::Viewport vp = panes_.empty() ? render::Viewport{} : panes_.front().viewport();
    auto dragTo = [&](double x, double y) {
        const render::MouseButton button = dragButton_ == GLFW_MOUSE_BUTTON_LEFT     ? render::MouseButton::Left
                                           : dragButton_ == GLFW_MOUSE_BUTTON_MIDDLE ? render::MouseButton::Middle
                                                                                     : render::MouseButton::Right;
        camera_.drag(button, float(x - dragX_) * scale, float(y - dragY_) * scale, vp);
        dragX_ = x;
        dragY_ = y;
    };
    // Events are handled in the order they came, so a press, a move and a release that
    // arrive between two frames still make a drag.
    const std::vector<InputEvent> events = std::move(events_);
    events_.clear();
    for (const InputEvent& e : events) {
        switch (e.kind) {
            case InputEvent::Key: {
                if (io.WantCaptureKeyboard || modal) break;  // typed into a field, or a dialog is up (it handles Esc)
                if (e.code == GLFW_KEY_ESCAPE && e.mods == 0) {
                    escape();
                    break;
                }
                if (routeToTools(e)) break;
                const auto bound = findKey(keys_, e.code, e.mods);
                if (!bound) break;
                if (bound->owner) {
                    ToolContext ctx = context();
                    bound->owner->onKey(ctx, bound->binding->action);
                } else {
                    perform(static_cast<ViewerAction>(bound->binding->action));
                }
                break;
            }
            case InputEvent::Button: {
                if (e.pressed) pressMods_ = e.mods;  // as they were at the click, even if released since
                const bool captured = capture_ && !e.pressed && e.code == captureButton_;
                if (captured) {
                    ToolContext ctx = context();
                    capture_->onInput(ctx, e);
                    capture_ = nullptr;
                    captureButton_ = -1;
                    break;
                }
                if (e.pressed && dragButton_ < 0 && !io.WantCaptureMouse && !modal) {
                    if (routeToTools(e)) break;
                    if (!context().paneAt(e.x, e.y)) break;
                    dragButton_ = e.code;
                    dragX_ = e.x;
                    dragY_ = e.y;
                } else if (!e.pressed && e.code == dragButton_) {
                    dragTo(e.x, e.y);
                    dragButton_ = -1;
                } else if (!e.pressed && !io.WantCaptureMouse && !modal) {
                    routeToTools(e);
                }
                break;
            }
            case InputEvent::Move:
                if (dragButton_ >= 0) dragTo(e.x, e.y);
                else if (capture_ || (!io.WantCaptureMouse && !modal)) routeToTools(e);
                break;
            case InputEvent::Scroll:
                if (io.WantCaptureMouse || modal) break;
                if (!routeToTools(e)) camera_.wheel(float(e.y));
                break;
        }
    }
}

// Esc closes what is open, the innermost first, and does nothing else: an open menu or popup,
// then whatever a tool is in the middle of (it consumes Esc), then the Help window.
void ViewerApp::escape() {
    if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel)) {
        ImGui::ClosePopupsExceptModals();
        return;
    }
    if (routeToTools({InputEvent::Key, GLFW_KEY_ESCAPE, 0, true, cursorX_, cursorY_})) return;
    if (helpOpen_) helpOpen_ = false;
}

void ViewerApp::perform(ViewerAction action) {
    switch (action) {
        case ViewerAction::OpenModel: fileDialog_.open(FileDialogPurpose::OpenModel, doc_.sourceLabel()); break;
        case ViewerAction::LoadPose:
            if (doc_.activeInstance() >= 0)
                fileDialog_.open(FileDialogPurpose::LoadPose, doc_.record(doc_.activeInstance()).posePath);
            break;
        case ViewerAction::SavePose: {
            const int i = doc_.activeInstance();
            if (i < 0) break;
            const std::string& path = doc_.record(i).posePath;
            fileDialog_.open(FileDialogPurpose::SavePose, path.empty() ? doc_.instance(i).name + ".pose" : path);
            break;
        }
        case ViewerAction::SaveBitmap:
            fileDialog_.open(FileDialogPurpose::SaveBitmap,
                             (doc_.activeInstance() >= 0 ? doc_.instance(doc_.activeInstance()).name : "scene") + ".png");
            break;
        case ViewerAction::Undo: undo(); break;
        case ViewerAction::Redo: redo(); break;
        case ViewerAction::Help: helpOpen_ = !helpOpen_; break;
        case ViewerAction::Quit: requestQuit(); break;
    }
}

// ---- frames --------------------------------------------------------------------------

void ViewerApp::run() {
    while (!quit_) {
        bool busy = false;
        for (const auto& t : tools_) busy = busy || t->busy();
        const double untilClear = status_.secondsLeft();
        if (framesToDraw_ > 0) {
            --framesToDraw_;
            glfwPollEvents();
        } else if (busy) {
            glfwWaitEventsTimeout(0.1);  // a progress bar moves
            framesToDraw_ = 1;
        } else if (untilClear >= 0) {
            glfwWaitEventsTimeout(untilClear + 0.05);  // the message clears itself then
        } else {
            glfwWaitEvents();  // nothing changes on screen until something happens
        }
        frame();
    }
}

ScreenRect ViewerApp::sceneArea() const {
    int ww = 1, wh = 1;
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    return {panelWidth_, menuHeight_, std::max(panelWidth_ + 1.0f, float(ww)), std::max(menuHeight_ + 1.0f, float(wh))};
}

void ViewerApp::layoutPanes() {
    std::vector<PaneSpec> specs{{&doc_.scene(), view_.methodOverride, {}}};
    {
        ToolContext ctx{doc_, view_, camera_, panes_, probe_, status_, pressMods_};
        for (const auto& t : tools_) t->layoutPanes(ctx, specs);
    }
    if (specs.empty()) specs.push_back({&doc_.scene(), view_.methodOverride, {}});
    if (specs.size() > 4) specs.resize(4);
    int fbw = 1, fbh = 1, ww = 1, wh = 1;
    window_.framebufferSize(fbw, fbh);
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    const float scale = ww > 0 ? float(fbw) / float(ww) : 1.0f;
    const std::vector<ScreenRect> rects = paneRects(sceneArea(), int(specs.size()));
    panes_.clear();
    for (std::size_t i = 0; i < specs.size(); ++i) panes_.emplace_back(specs[i], rects[i], scale, fbh, camera_);
}

void ViewerApp::frame() {
    imgui_->beginFrame();
    probe_.beginFrame();
    status_.setTime(glfwGetTime());
    for (const std::string& path : droppedFiles_) onFileDropped(path);
    droppedFiles_.clear();
    handleInput();
    {
        ToolContext ctx = context();
        for (const auto& t : tools_) t->update(ctx);
    }
    layoutPanes();
    drawMenuBar();
    drawSidePanel();
    drawToolWindows();
    drawHelpWindow();
    drawStatusBar();
    drawDialogs();
    drawOverlays();
    drawPaneLabels();
    updateTitle();
    recordProbeState();

    int fbw = 1, fbh = 1;
    window_.framebufferSize(fbw, fbh);
    glViewport(0, 0, fbw, fbh);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawScene();
    if (!pendingBitmap_.empty()) {
        saveBitmap(pendingBitmap_);
        pendingBitmap_.clear();
        framesToDraw_ = 2;  // show the status line
    }
    glViewport(0, 0, fbw, fbh);
    glDisable(GL_SCISSOR_TEST);
    imgui_->endFrame();
    window_.swapBuffers();
    probe_.endFrame();
}

void ViewerApp::drawScene() {
    view_.selectedJoints = doc_.selection().joints();
    ToolContext ctx = context();
    for (const PaneView& pane : panes_) {
        render::ViewOptions options = view_;
        options.methodOverride = pane.spec().method;
        renderer_->draw(pane.scene(), camera_, options, pane.viewport());
        const render::Viewport& vp = pane.viewport();
        glViewport(vp.x, vp.y, vp.width, vp.height);
        glScissor(vp.x, vp.y, vp.width, vp.height);
        glEnable(GL_SCISSOR_TEST);
        for (const auto& t : tools_) t->draw3D(ctx, pane);
        glDisable(GL_SCISSOR_TEST);
    }
}

void ViewerApp::drawOverlays() {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    ToolContext ctx = context();
    for (const PaneView& pane : panes_) {
        const ScreenRect& r = pane.rect();
        dl->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), false);
        const Overlay overlay(dl, pane);
        for (const auto& t : tools_) t->drawOverlay(ctx, overlay);
        dl->PopClipRect();
    }
}

}  // namespace marionette::app
