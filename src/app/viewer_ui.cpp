// The viewer's own UI: the menu bar (its menus, with every tool's items inside), the side
// panel (a section per tool), tool windows, the Help window, the status bar, the file
// dialogs and the unsaved-changes question, and the actions behind them.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <exception>
#include <filesystem>

#include "app/viewer_app.hpp"
#include "render/image.hpp"

namespace marionette::app {

namespace {

const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);
const ImVec4 kWarningColor(1.0f, 0.8f, 0.35f, 1.0f);

const char* shortcutFor(ViewerAction action) {
    for (const KeyBinding& k : viewerKeys())
        if (k.action == static_cast<int>(action)) return k.keyName;
    return nullptr;
}

const char* menuName(Menu m) {
    switch (m) {
        case Menu::File: return "File";
        case Menu::Edit: return "Edit";
        case Menu::View: return "View";
        case Menu::Skinning: return "Skinning";
        case Menu::Weights: return "Weights";
        case Menu::Tools: return "Tools";
        case Menu::Help: return "Help";
    }
    return "?";
}

bool isPoseFile(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    return ext == ".pose";
}

}  // namespace

// ---- menus ----------------------------------------------------------------------------

void ViewerApp::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    menuHeight_ = ImGui::GetWindowSize().y;
    ToolContext ctx = context();
    auto item = [this](const char* label, ViewerAction action, bool enabled = true) {
        if (ImGui::MenuItem(label, shortcutFor(action), false, enabled)) perform(action);
    };
    for (Menu menu : {Menu::File, Menu::Edit, Menu::View, Menu::Skinning, Menu::Weights, Menu::Tools, Menu::Help}) {
        const bool open = ImGui::BeginMenu(menuName(menu));
        probe_.item(std::string("menu:") + menuName(menu));
        if (!open) continue;
        switch (menu) {
            case Menu::File:
                item("Open model...", ViewerAction::OpenModel);
                item("Load pose...", ViewerAction::LoadPose, doc_.activeInstance() >= 0);
                item("Save pose...", ViewerAction::SavePose, doc_.activeInstance() >= 0);
                item("Save bitmap file...", ViewerAction::SaveBitmap);
                break;
            case Menu::Edit: {
                // What will be undone and redone, by name.
                const History& h = doc_.history();
                const std::string undo = h.canUndo() ? "Undo " + h.undoLabel() : "Undo";
                const std::string redo = h.canRedo() ? "Redo " + h.redoLabel() : "Redo";
                if (ImGui::MenuItem(undo.c_str(), "ctrl+z", false, h.canUndo())) this->undo();
                probe_.item("edit:undo");
                if (ImGui::MenuItem(redo.c_str(), "ctrl+shift+z", false, h.canRedo())) this->redo();
                probe_.item("edit:redo");
                break;
            }
            case Menu::Tools:
                for (const auto& t : tools_)
                    if (t->panelPlace() != PanelPlace::None) {
                        if (ImGui::MenuItem(t->name(), nullptr, t->open)) t->open = !t->open;
                        probe_.item(std::string("menu:tool:") + t->name());
                    }
                break;
            case Menu::Help:
                if (ImGui::MenuItem("Keys and mouse", shortcutFor(ViewerAction::Help), helpOpen_)) helpOpen_ = !helpOpen_;
                break;
            default: break;
        }
        for (const auto& t : tools_) t->drawMenu(ctx, menu);
        if (menu == Menu::File) {
            ImGui::Separator();
            item("Quit", ViewerAction::Quit);
        }
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

// ---- panels -----------------------------------------------------------------------------

void ViewerApp::drawSidePanel() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + menuHeight_));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_, vp->Size.y - menuHeight_));
    ImGui::Begin("panel", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
    const int active = doc_.activeInstance();
    if (active >= 0) {
        const Character& c = doc_.instance(active).character();
        ImGui::Text("%s%s", doc_.instance(active).name.c_str(), doc_.poseModified(active) ? "  (pose not saved)" : "");
        ImGui::TextDisabled("%d joints, %d vertices, %d triangles", c.skeleton.size(), c.mesh.vertexCount(),
                            c.mesh.triangleCount());
    }
    ToolContext ctx = context();
    std::vector<Tool*> sections;
    for (const auto& t : tools_)
        if (t->panelPlace() == PanelPlace::SidePanel && t->open) sections.push_back(t.get());
    for (std::size_t k = 0; k < sections.size(); ++k) {
        Tool* t = sections[k];
        // What the sections after this one took last frame (header and content), so a tool
        // can size a list to the space left without pushing them out of the panel.
        ctx.spaceBelow = 0;
        for (std::size_t later = k + 1; later < sections.size(); ++later) {
            const auto it = sectionHeights_.find(sections[later]);
            ctx.spaceBelow += it != sectionHeights_.end() ? it->second : ImGui::GetFrameHeightWithSpacing();
        }
        if (t->reveal) {
            ImGui::SetNextItemOpen(true);
            t->reveal = false;
        }
        const float top = ImGui::GetCursorPosY();
        ImGui::PushID(t);
        const bool expanded = ImGui::CollapsingHeader(t->name(), t->startsExpanded() ? ImGuiTreeNodeFlags_DefaultOpen : 0);
        probe_.item(std::string("section:") + t->name());  // for window tests that open a section
        if (expanded) t->drawPanel(ctx);
        ImGui::PopID();
        sectionHeights_[t] = ImGui::GetCursorPosY() - top;
    }
    ImGui::End();
}

void ViewerApp::drawToolWindows() {
    ToolContext ctx = context();
    for (const auto& t : tools_) {
        if (t->panelPlace() != PanelPlace::Window || !t->open) continue;
        if (t->reveal) {
            ImGui::SetNextWindowFocus();
            t->reveal = false;
        }
        const ImGuiViewport* vp = ImGui::GetMainViewport();
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + panelWidth_ + 20, vp->Pos.y + menuHeight_ + 20), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(360, 260), ImGuiCond_FirstUseEver);
        if (ImGui::Begin(t->name(), &t->open)) t->drawPanel(ctx);
        ImGui::End();
    }
}

void ViewerApp::drawHelpWindow() {
    if (!helpOpen_) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560, 520), ImGuiCond_Appearing);
    if (ImGui::Begin("Keys and mouse", &helpOpen_)) {
        ImGui::TextWrapped("Mouse: left-drag rotates, middle-drag pans, right-drag or wheel zooms.");
        ImGui::TextWrapped("Joints: click selects, ctrl-click adds, shift-click selects a range.");
        ImGui::TextWrapped("Drop a model or a .pose file on the window to open it.");
        ImGui::Separator();
        // One table: the viewer's keys and every tool's, as the viewer acts on them.
        if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("key");
            ImGui::TableSetupColumn("does");
            ImGui::TableSetupColumn("from");
            ImGui::TableHeadersRow();
            for (const BoundKey& k : keys_) {
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(k.binding->keyName);
                ImGui::TableNextColumn();
                ImGui::TextWrapped("%s", k.binding->description);
                ImGui::TableNextColumn();
                ImGui::TextDisabled("%s", k.ownerName);
                probe_.item(std::string("help:") + k.binding->keyName);
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

// Messages sit at the bottom of the 3D view, over it: showing or clearing one moves nothing
// (not the panel's sliders, not the 3D view), however many lines a long error wraps to.
void ViewerApp::drawStatusBar() {
    if (status_.empty()) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const ImGuiStyle& style = ImGui::GetStyle();
    const ScreenRect area = sceneArea();
    const float width = area.width();
    const bool problem = status_.kind() != StatusLine::Kind::Info;
    const float textWidth = width - 2 * style.WindowPadding.x - (problem ? 30 : 0);
    const float height = ImGui::CalcTextSize(status_.text().c_str(), nullptr, false, textWidth).y + 2 * style.WindowPadding.y;
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + area.x0, vp->Pos.y + area.y1 - height));
    ImGui::SetNextWindowSize(ImVec2(width, height));
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("status", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing);
    if (problem) ImGui::PushStyleColor(ImGuiCol_Text, status_.kind() == StatusLine::Kind::Error ? kErrorColor : kWarningColor);
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + textWidth);
    ImGui::TextUnformatted(status_.text().c_str());  // wrapped at word boundaries
    ImGui::PopTextWrapPos();
    if (problem) ImGui::PopStyleColor();
    probe_.item("status");
    if (problem) {
        ImGui::SameLine(width - style.WindowPadding.x - 22);
        if (ImGui::SmallButton("x")) status_.dismiss();
        probe_.item("button:dismiss");
    }
    ImGui::End();
}

void ViewerApp::drawPaneLabels() {
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        const ScreenRect& r = panes_[i].rect();
        if (r.x0 > sceneArea().x0 + 0.5f) dl->AddLine(ImVec2(r.x0, r.y0), ImVec2(r.x0, r.y1), IM_COL32(230, 230, 230, 160), 2.0f);
        if (r.y0 > sceneArea().y0 + 0.5f) dl->AddLine(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y0), IM_COL32(230, 230, 230, 160), 2.0f);
        // The method in the corner of every pane, so what is on screen says how it was skinned.
        const std::string label = panes_[i].label();
        const ImVec2 at(r.x0 + 10, r.y0 + 8);
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2), IM_COL32(0, 0, 0, 110), 3.0f);
        dl->AddText(at, IM_COL32(255, 255, 255, 235), label.c_str());
    }
}

// ---- dialogs ----------------------------------------------------------------------------

void ViewerApp::drawDialogs() {
    if (auto path = fileDialog_.draw(&probe_)) onFileChosen(*path);

    if (confirmJustRequested_) {
        ImGui::OpenPopup("Unsaved changes");
        confirmJustRequested_ = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const bool quitting = confirm_ && confirm_->kind == Deferred::Quit;
        const int active = doc_.activeInstance();
        ImGui::Text("%s has changes that are not saved.", active >= 0 ? doc_.instance(active).name.c_str() : "The scene");
        ImGui::Text("%s", quitting ? "Quit anyway?" : "Open the other model anyway? (Edit > Undo brings this one back.)");
        if (ImGui::Button("Save pose...")) {
            afterSave_ = confirm_;
            confirm_.reset();
            ImGui::CloseCurrentPopup();
            perform(ViewerAction::SavePose);
        }
        ImGui::SameLine();
        const bool discard = ImGui::Button(quitting ? "Quit without saving" : "Open anyway");
        probe_.item("button:discard");
        if (discard) {
            const Deferred d = *confirm_;
            confirm_.reset();
            ImGui::CloseCurrentPopup();
            doDeferred(d);
        }
        ImGui::SameLine();
        const bool cancel = ImGui::Button("Cancel");
        probe_.item("button:cancel");
        const bool escape = !ImGui::IsWindowAppearing() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
        if (cancel || escape) {
            confirm_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

// ---- actions ----------------------------------------------------------------------------

void ViewerApp::undo() {
    const std::string label = doc_.history().undoLabel();
    if (doc_.undo()) status_.info("undid " + label);
}

void ViewerApp::redo() {
    const std::string label = doc_.history().redoLabel();
    if (doc_.redo()) status_.info("redid " + label);
}

// The one way out: every quit (q, ctrl+q, File > Quit, the window's close button) asks first
// when something is not saved.
void ViewerApp::requestQuit() {
    if (doc_.modified()) {
        confirm_ = Deferred{Deferred::Quit, {}, {}};
        confirmJustRequested_ = true;
    } else {
        quit_ = true;
    }
}

void ViewerApp::requestOpenModel(const std::string& path) {
    const Deferred open{Deferred::OpenModel, AssetSpec::fromArgument(path), path};
    if (doc_.modified()) {
        fileDialog_.close();  // one question at a time; it comes back if the model fails to load
        confirm_ = open;
        confirmJustRequested_ = true;
    } else {
        doDeferred(open);
    }
}

void ViewerApp::doDeferred(const Deferred& d) {
    if (d.kind == Deferred::Quit) {
        quit_ = true;
        return;
    }
    if (auto error = doc_.openModel(d.source)) {
        // The current scene stays; the user sees why in the dialog and the status line, and
        // can correct the path.
        if (!fileDialog_.isOpen()) fileDialog_.open(FileDialogPurpose::OpenModel, d.path);
        fileDialog_.showError(*error);
        status_.error(*error);
        return;
    }
    fileDialog_.close();
    layoutPanes();
    context().frameScene();
    const Character& c = doc_.instance(0).character();
    std::string message = "opened " + d.source.describe();
    for (const auto& w : c.warnings) message += "\nwarning: " + w;
    if (c.warnings.empty()) status_.info(message);
    else status_.warning(message);
}

void ViewerApp::onFileDropped(const std::string& path) {
    if (fileDialog_.isOpen() || confirm_) return;  // a question is open: answer it first
    if (isPoseFile(path)) {
        const int i = doc_.activeInstance();
        if (i < 0) return;
        if (auto error = doc_.loadPose(i, path)) status_.error(*error);
        else status_.info("loaded pose " + path);
        return;
    }
    requestOpenModel(path);
}

void ViewerApp::onFileChosen(const std::string& path) {
    const int active = doc_.activeInstance();
    switch (fileDialog_.purpose()) {
        case FileDialogPurpose::OpenModel: requestOpenModel(path); return;
        case FileDialogPurpose::LoadPose:
            if (auto error = doc_.loadPose(active, path)) {
                fileDialog_.showError(*error);
                status_.error(*error);
                return;
            }
            status_.info("loaded pose " + path);
            break;
        case FileDialogPurpose::SavePose:
            if (auto error = doc_.savePose(active, path)) {
                fileDialog_.showError(*error);
                status_.error(*error);
                return;
            }
            status_.info("saved pose " + path);
            fileDialog_.close();
            if (afterSave_) {
                const Deferred next = *afterSave_;
                afterSave_.reset();
                doDeferred(next);
            }
            return;
        case FileDialogPurpose::SaveBitmap:
            if (!render::isSupportedImagePath(path)) {
                fileDialog_.showError(path + ": give a .png, .jpg or .jpeg name");
                return;
            }
            pendingBitmap_ = path;  // written from the next frame, without the panels over it
            break;
        case FileDialogPurpose::AddModel:
        case FileDialogPurpose::OpenScene:
        case FileDialogPurpose::SaveScene: break;  // the Scene tool's own dialog (scene_tool.cpp)
        case FileDialogPurpose::LoadKeys:
        case FileDialogPurpose::SaveKeys:
        case FileDialogPurpose::ApplyMotion: break;  // the timeline's own dialog
    }
    fileDialog_.close();
}

void ViewerApp::saveBitmap(const std::string& path) {
    int fbw = 1, fbh = 1, ww = 1, wh = 1;
    window_.framebufferSize(fbw, fbh);
    glfwGetWindowSize(window_.handle(), &ww, &wh);
    const PaneView all({&doc_.scene(), nullptr, {}}, sceneArea(), ww > 0 ? float(fbw) / float(ww) : 1.0f, fbh, camera_);
    const render::Viewport& vp = all.viewport();
    try {
        glReadBuffer(GL_BACK);
        render::writeImage(path, render::readPixels(vp.x, vp.y, vp.width, vp.height));
        status_.info("saved " + path + " (" + std::to_string(vp.width) + "x" + std::to_string(vp.height) + ")");
    } catch (const std::exception& e) {
        status_.error(e.what());
    }
}

void ViewerApp::updateTitle() {
    const int active = doc_.activeInstance();
    const std::string name = active >= 0 ? doc_.instance(active).character().name : doc_.sourceLabel();
    const std::string title = "Marionette - " + name + (doc_.modified() ? " *" : "");
    if (title != lastTitle_) window_.setTitle(title);
    lastTitle_ = title;
}

void ViewerApp::recordProbeState() {
    if (!probe_.enabled()) return;
    const int active = doc_.activeInstance();
    probe_.state("character", active >= 0 ? doc_.instance(active).character().name : "-");
    probe_.state("modified", doc_.modified() ? "yes" : "no");
    probe_.state("dialog", confirm_                          ? "unsaved"
                           : fileDialog_.askingToReplace() ? "replace"
                           : fileDialog_.isOpen()          ? "file"
                                                           : "none");
    probe_.state("panes", std::to_string(panes_.size()));
    for (std::size_t i = 0; i < panes_.size(); ++i) probe_.state("pane" + std::to_string(i), panes_[i].label());
    probe_.state("status", status_.empty() ? "-" : status_.text().substr(0, status_.text().find('\n')));
    probe_.state("undo", doc_.history().canUndo() ? doc_.history().undoLabel() : "-");
    probe_.state("redo", doc_.history().canRedo() ? doc_.history().redoLabel() : "-");
    probe_.state("help", helpOpen_ ? "open" : "closed");
    probe_.state("popup", ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel) ? "open" : "none");
    char camera[128];
    std::snprintf(camera, sizeof camera, "%.4f %.4f %.4f", camera_.yaw, camera_.pitch, camera_.distance);
    probe_.state("camera", camera);
}

}  // namespace marionette::app
