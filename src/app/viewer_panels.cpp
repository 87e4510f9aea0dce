// The viewer's ImGui: menu bar, side panel (view, weights, joints and their sliders),
// dialogs, and the labels over split panes. Everything here only reads state and calls
// perform() or the document; nothing here deforms or draws the character.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "app/slider_format.hpp"
#include "app/viewer_app.hpp"
#include "render/color_modes.hpp"

namespace marionette::app {

namespace {

constexpr float kPi = 3.14159265358979f;
const ImVec4 kErrorColor(1.0f, 0.45f, 0.4f, 1.0f);

const char* shortcutFor(ViewerAction action) {
    for (const auto& b : keyBindings())
        if (b.action == action) return b.keyName;
    return nullptr;
}

bool containsIgnoringCase(const std::string& text, const std::string& part) {
    auto lower = [](unsigned char c) { return std::tolower(c); };
    return std::search(text.begin(), text.end(), part.begin(), part.end(),
                       [&](char a, char b) { return lower(a) == lower(b); }) != text.end();
}

const char* colorModeLabel(render::ColorMode m) { return render::colorModeInfo(m).label; }

// Two radio buttons on one line for a choice of 0 or 1; true when the user changed it.
bool radioPair(const char* first, const char* second, int& value) {
    bool changed = ImGui::RadioButton(first, &value, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton(second, &value, 1);
    return changed;
}

void drawLegend(const render::Legend& legend) {
    if (legend.empty()) return;
    ImGui::TextUnformatted(legend.title.c_str());
    if (legend.continuous) {
        // A ramp: the stops as one bar, their labels under the ends and the middle.
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetFrameHeight();
        const int n = int(legend.entries.size());
        for (int i = 0; i + 1 < n; ++i) {
            const Vec3& a = legend.entries[i].color;
            const Vec3& b = legend.entries[i + 1].color;
            const ImU32 ca = ImGui::GetColorU32(ImVec4(a.x(), a.y(), a.z(), 1));
            const ImU32 cb = ImGui::GetColorU32(ImVec4(b.x(), b.y(), b.z(), 1));
            dl->AddRectFilledMultiColor(ImVec2(p.x + w * i / (n - 1), p.y), ImVec2(p.x + w * (i + 1) / (n - 1), p.y + h),
                                        ca, cb, cb, ca);
        }
        ImGui::Dummy(ImVec2(w, h));
        if (n >= 2) {
            ImGui::TextUnformatted(legend.entries.front().label.c_str());
            const std::string& last = legend.entries.back().label;
            ImGui::SameLine(std::max(0.0f, w - ImGui::CalcTextSize(last.c_str()).x));
            ImGui::TextUnformatted(last.c_str());
        }
        return;
    }
    // Categories (joints, counts): a swatch and a label each, two columns.
    if (ImGui::BeginTable("legend", 2)) {
        for (const auto& e : legend.entries) {
            ImGui::TableNextColumn();
            ImGui::ColorButton(("##" + e.label).c_str(), ImVec4(e.color.x(), e.color.y(), e.color.z(), 1),
                               ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker, ImVec2(12, 12));
            ImGui::SameLine();
            ImGui::TextUnformatted(e.label.c_str());
        }
        ImGui::EndTable();
    }
}

}  // namespace

void ViewerApp::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    menuHeight_ = ImGui::GetWindowSize().y;
    auto item = [this](const char* label, ViewerAction action, bool selected = false, bool enabled = true) {
        if (ImGui::MenuItem(label, shortcutFor(action), selected, enabled)) perform(action);
    };
    if (ImGui::BeginMenu("File")) {
        item("Open model...", ViewerAction::OpenModel);
        item("Load pose...", ViewerAction::LoadPose);
        item("Save pose...", ViewerAction::SavePose);
        item("Save bitmap file...", ViewerAction::SaveBitmap);
        ImGui::Separator();
        item("Quit", ViewerAction::Quit);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        item("Skeleton (off: mesh)", ViewerAction::ToggleSkeletonMesh, view_.showSkeleton);
        item("World axes", ViewerAction::ToggleAxes, view_.showAxes);
        item("Floor grid", ViewerAction::ToggleFloor, view_.showFloor);
        item("Smooth shading", ViewerAction::ToggleSmoothShading, view_.shading == render::Shading::Smooth);
        ImGui::Separator();
        item("Frame the character", ViewerAction::FrameCharacter);
        item("Reset pose", ViewerAction::ResetPose);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Skinning")) {
        for (const SkinningMethod* m : skinningMethods())
            if (ImGui::MenuItem(m->label, nullptr, m == &doc_.skinningMethod())) doc_.setSkinningMethod(*m);
        item("Split view: LBS | DQS", ViewerAction::ToggleSplitView, doc_.comparison() == Comparison::SkinningMethods);
        ImGui::Separator();
        const bool gpu = view_.skinningDevice == render::SkinningDevice::Gpu;
        if (ImGui::MenuItem("Skin on the CPU", nullptr, !gpu)) view_.skinningDevice = render::SkinningDevice::Cpu;
        if (ImGui::MenuItem("Skin on the GPU (vertex shader)", nullptr, gpu)) view_.skinningDevice = render::SkinningDevice::Gpu;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Weights")) {
        for (const auto& mode : render::colorModes()) {
            if (ImGui::MenuItem(mode.label, nullptr, view_.colorMode == mode.mode)) {
                view_.colorMode = mode.mode;
                showWeightsSection_ = true;
            }
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Compute automatic weights (bone heat)", nullptr, false, !weightsJob_.running()))
            weightsJob_.start(doc_.characterPtr());
        const bool cmp = doc_.comparison() == Comparison::WeightSources;
        if (ImGui::MenuItem("Compare: file | automatic", nullptr, cmp, doc_.hasAutomaticWeights()))
            doc_.setComparison(cmp ? Comparison::None : Comparison::WeightSources);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        ImGui::TextUnformatted("Mouse: left-drag rotates, middle-drag pans, right-drag or wheel zooms.");
        ImGui::TextUnformatted("Joints: click selects, ctrl-click adds, shift-click selects a range.");
        ImGui::Separator();
        if (ImGui::BeginTable("keys", 2)) {
            for (const auto& b : keyBindings()) {
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(b.keyName);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(b.description);
            }
            ImGui::EndTable();
        }
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void ViewerApp::drawSidePanel() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + menuHeight_));
    ImGui::SetNextWindowSize(ImVec2(panelWidth_, vp->Size.y - menuHeight_));
    ImGui::Begin("panel", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
    const Character& c = doc_.character();
    ImGui::Text("%s%s", c.name.c_str(), doc_.poseModified() ? "  (pose not saved)" : "");
    ImGui::TextDisabled("%d joints, %d vertices, %d triangles", c.skeleton.size(), c.mesh.vertexCount(),
                        c.mesh.triangleCount());
    if (!status_.empty()) {
        if (statusIsError_) ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
        ImGui::TextWrapped("%s", status_.c_str());
        if (statusIsError_) ImGui::PopStyleColor();
    }
    // The joints first: posing is what the viewer is for; the options also live in the menus.
    if (ImGui::CollapsingHeader("Joints", ImGuiTreeNodeFlags_DefaultOpen)) drawJointSection();
    if (ImGui::CollapsingHeader("View")) drawViewSection();
    if (showWeightsSection_) {  // a coloring was just picked: show its legend
        ImGui::SetNextItemOpen(true);
        showWeightsSection_ = false;
    }
    if (ImGui::CollapsingHeader("Weights")) drawWeightsSection();
    ImGui::End();
}

void ViewerApp::drawViewSection() {
    int shown = view_.showSkeleton ? 1 : 0;
    if (radioPair("Mesh", "Skeleton", shown)) {
        view_.showSkeleton = shown == 1;
        view_.showMesh = shown == 0;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("(s)");
    ImGui::Checkbox("Axes (a)", &view_.showAxes);
    ImGui::SameLine();
    ImGui::Checkbox("Floor (g)", &view_.showFloor);
    bool smooth = view_.shading == render::Shading::Smooth;
    ImGui::SameLine();
    if (ImGui::Checkbox("Smooth (n)", &smooth)) view_.shading = smooth ? render::Shading::Smooth : render::Shading::Flat;

    ImGui::TextUnformatted("Skinning (d)");
    for (const SkinningMethod* m : skinningMethods()) {
        ImGui::SameLine();
        if (ImGui::RadioButton(m->shortLabel, m == &doc_.skinningMethod())) doc_.setSkinningMethod(*m);
    }
    bool split = doc_.comparison() == Comparison::SkinningMethods;
    if (ImGui::Checkbox("Split view: LBS | DQS (v)", &split))
        doc_.setComparison(split ? Comparison::SkinningMethods : Comparison::None);
    bool gpu = view_.skinningDevice == render::SkinningDevice::Gpu;
    if (ImGui::Checkbox("Skin on the GPU", &gpu))
        view_.skinningDevice = gpu ? render::SkinningDevice::Gpu : render::SkinningDevice::Cpu;
    if (ImGui::Button("Frame (f)")) frameCharacter();
    ImGui::SameLine();
    if (ImGui::Button("Reset pose (r)")) doc_.resetPose();
}

void ViewerApp::drawWeightsSection() {
    ImGui::SetNextItemWidth(-1);
    if (ImGui::BeginCombo("##colors", colorModeLabel(view_.colorMode))) {
        for (const auto& mode : render::colorModes())
            if (ImGui::Selectable(mode.label, mode.mode == view_.colorMode)) view_.colorMode = mode.mode;
        ImGui::EndCombo();
    }
    if (view_.colorMode == render::ColorMode::WeightHeat && selection_.empty())
        ImGui::TextDisabled("select a joint below to see its weights");
    view_.selectedJoints.clear();
    for (int j : selection_.selected(listOrder_)) view_.selectedJoints.push_back({0, j});
    // The legend describes the weights on screen: the right pane's when comparing.
    const auto panes = doc_.panes();
    drawLegend(render::legendFor(panes.back().instance().character(), view_.colorMode, view_.effectiveHeatJoint()));

    ImGui::Separator();
    if (weightsJob_.running()) {
        ImGui::ProgressBar(weightsJob_.progress(), ImVec2(-1, 0), "computing bone heat weights");
    } else if (ImGui::Button("Compute automatic weights")) {
        weightsJob_.start(doc_.characterPtr());
    }
    if (doc_.hasAutomaticWeights()) {
        int source = doc_.weightSource() == WeightSource::Automatic ? 1 : 0;
        if (radioPair("File weights", "Automatic", source))
            doc_.setWeightSource(source == 1 ? WeightSource::Automatic : WeightSource::File);
        bool cmp = doc_.comparison() == Comparison::WeightSources;
        if (ImGui::Checkbox("Side by side: file | automatic", &cmp))
            doc_.setComparison(cmp ? Comparison::WeightSources : Comparison::None);
        for (const auto& note : doc_.automaticWeightNotes()) ImGui::TextWrapped("- %s", note.c_str());
    }
}

void ViewerApp::drawJointSection() {
    ImGui::SetNextItemWidth(-1);
    if (focusJointFilter_) {
        ImGui::SetKeyboardFocusHere();
        focusJointFilter_ = false;
    }
    ImGui::InputTextWithHint("##filter", "filter joints by name (ctrl+f)", &jointFilter_);
    probe_.item("filter");
    const Skeleton& s = doc_.character().skeleton;
    const float rowHeight = ImGui::GetTextLineHeightWithSpacing();
    const float listHeight = std::min(float(s.size()) * rowHeight + 8.0f, 12.0f * rowHeight);
    ImGui::BeginChild("joint list", ImVec2(0, listHeight), true);
    const float x0 = ImGui::GetCursorPosX();
    for (int j : listOrder_) {
        const std::string& name = s.joint(j).name;
        if (!jointFilter_.empty() && !containsIgnoringCase(name, jointFilter_)) continue;
        ImGui::SetCursorPosX(x0 + 12.0f * depth_[j]);
        if (ImGui::Selectable((name + "##" + std::to_string(j)).c_str(), selection_.contains(j)))
            selection_.click(j, clickMods_, listOrder_);
        probe_.item("joint:" + name);
    }
    ImGui::EndChild();

    const std::vector<int> selected = selection_.selected(listOrder_);
    if (selected.empty()) {
        ImGui::TextDisabled("click a joint to show its angle sliders;\nshift- or ctrl-click for several");
        return;
    }
    for (int j : selected) {
        ImGui::PushID(j);
        ImGui::TextUnformatted(s.joint(j).name.c_str());
        ImGui::SameLine(ImGui::GetContentRegionAvail().x - 30);
        Vec3 e = doc_.jointEuler(j);
        bool changed = false;
        if (ImGui::SmallButton("0")) {
            e.setZero();
            changed = true;
        }
        static const char* const kAxes[3] = {"X", "Y", "Z"};
        for (int axis = 0; axis < 3; ++axis) {
            ImGui::SetNextItemWidth(-20);
            changed |= ImGui::SliderFloat(kAxes[axis], &e[axis], -kPi, kPi, angleSliderFormat(e[axis]));
            probe_.item("slider:" + s.joint(j).name + ":" + kAxes[axis]);
        }
        if (changed) doc_.setJointEuler(j, e);
        ImGui::PopID();
    }
}

void ViewerApp::drawDialogs() {
    if (auto path = fileDialog_.draw()) onFileChosen(*path);

    if (confirmJustRequested_) {
        ImGui::OpenPopup("Unsaved pose");
        confirmJustRequested_ = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Unsaved pose", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const bool quitting = confirm_ && confirm_->kind == Deferred::Quit;
        ImGui::Text("The pose of %s has changes that are not saved.", doc_.character().name.c_str());
        ImGui::Text("%s", quitting ? "Quit anyway?" : "Open the other model anyway?");
        if (ImGui::Button("Save pose...")) {
            afterSave_ = confirm_;
            confirm_.reset();
            ImGui::CloseCurrentPopup();
            perform(ViewerAction::SavePose);
        }
        ImGui::SameLine();
        const bool discard = ImGui::Button(quitting ? "Quit without saving" : "Discard the pose");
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
        // Esc cancels, but not the Esc press that asked to quit and opened this question.
        const bool escape = !ImGui::IsWindowAppearing() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
        if (cancel || escape) {
            confirm_.reset();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

void ViewerApp::drawPaneLabels() {
    const auto panes = doc_.panes();
    if (panes.size() < 2) return;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float left = vp->Pos.x + panelWidth_, top = vp->Pos.y + menuHeight_;
    const float width = (vp->Size.x - panelWidth_) / float(panes.size());
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    for (std::size_t i = 0; i < panes.size(); ++i) {
        const float x = left + width * float(i);
        if (i > 0) dl->AddLine(ImVec2(x, top), ImVec2(x, vp->Pos.y + vp->Size.y), IM_COL32(230, 230, 230, 160), 2.0f);
        dl->AddText(ImVec2(x + 10, top + 8), IM_COL32(255, 255, 255, 230), panes[i].label.c_str());
    }
}

}  // namespace marionette::app
