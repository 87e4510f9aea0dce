// The joint list and the angle sliders: the assignment's posing UI, as a tool.
//
// The list shows the active instance's joints depth first, indented by depth, through
// ImGuiListClipper (only the visible rows are laid out, so a 200,000-joint chain scrolls
// smoothly), narrowed by a filter that matches names case-insensitively. It scrolls to a
// selection made elsewhere (picking in the 3D view, an outliner). Each selected joint gets X,
// Y and Z sliders: R = Rz*Ry*Rx on top of its rest rotation. A slider drag, press to
// release, is one edit (one PoseEdit, merged frame by frame within the drag's gesture).
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "app/document/pose_commands.hpp"
#include "app/slider_format.hpp"
#include "app/tools/tool.hpp"

namespace marionette::app {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kIndent = 12.0f;  // per level of the tree

enum Action { ResetPose, FindJoint };

const KeyBinding kKeys[] = {
    {GLFW_KEY_R, 0, ResetPose, "r", "reset the pose (bind pose)"},
    {GLFW_KEY_F, GLFW_MOD_CONTROL, FindJoint, "ctrl+f", "find a joint by name"},
};

std::string lowerCase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// -0.000 reads as a mistake: a value the user never set shows as 0.
float forDisplay(float v) { return std::fabs(v) < 5e-7f ? 0.0f : v; }

class JointsTool final : public Tool {
public:
    const char* name() const override { return "Joints"; }
    bool startsExpanded() const override { return true; }
    std::span<const KeyBinding> keys() const override { return kKeys; }

    void onKey(ToolContext& ctx, int action) override {
        if (action == ResetPose) resetPose(ctx);
        if (action == FindJoint) {
            focusFilter_ = true;
            open = true;
            reveal = true;
        }
    }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        if (menu != Menu::Edit) return;
        ImGui::Separator();
        if (ImGui::MenuItem("Reset pose", "r", false, ctx.document.activeInstance() >= 0)) resetPose(ctx);
        if (ImGui::MenuItem("Find joint...", "ctrl+f")) onKey(ctx, FindJoint);
    }

    void update(ToolContext& ctx) override {
        Document& doc = ctx.document;
        if (doc.sceneRevision() != sceneRevision_) {
            sceneRevision_ = doc.sceneRevision();
            hints_.clear();
        }
        const int active = doc.activeInstance();
        const Character* c = active >= 0 ? &doc.instance(active).character() : nullptr;
        if (c != character_) {
            character_ = c;
            rebuildList();
        }
        // The selection as the probe reports it (names, list order).
        std::string selected;
        for (int j : selectedJoints(ctx)) {
            if (!selected.empty()) selected += ',';
            selected += c->skeleton.joint(j).name;
        }
        ctx.probe.state("selected", selected.empty() ? "-" : selected);
        ctx.probe.state("filter", filter_.empty() ? "-" : filter_);
        for (int j : selectedJoints(ctx)) {
            const Vec3 e = angles(ctx, {active, j});
            char text[96];
            std::snprintf(text, sizeof text, "%.4f %.4f %.4f", forDisplay(e.x()), forDisplay(e.y()), forDisplay(e.z()));
            ctx.probe.state("angles:" + c->skeleton.joint(j).name, text);
        }
    }

    void drawPanel(ToolContext& ctx) override {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0 || !character_) {
            ImGui::TextDisabled("the scene is empty");
            return;
        }
        drawFilter(ctx);
        drawList(ctx, active);
        drawSliders(ctx, active);
    }

private:
    std::vector<int> selectedJoints(const ToolContext& ctx) const {
        const int active = ctx.document.activeInstance();
        return active < 0 ? std::vector<int>{} : ctx.document.selection().jointsOf(active, order_);
    }

    void rebuildList() {
        order_.clear();
        depth_.clear();
        lowerNames_.clear();
        if (character_) {
            const Skeleton& s = character_->skeleton;
            order_ = s.topologicalOrder();
            depth_.assign(s.size(), 0);
            for (int j : order_)
                if (s.joint(j).parent >= 0) depth_[j] = depth_[s.joint(j).parent] + 1;
            for (int j = 0; j < s.size(); ++j) lowerNames_.push_back(lowerCase(s.joint(j).name));
        }
        listChanged_ = true;
    }

    void refilter() {
        if (!listChanged_ && filteredFor_ == filter_) return;
        listChanged_ = false;
        filteredFor_ = filter_;
        keepSelectionInView_ = true;  // the rows moved: bring the selection back into view
        rows_.clear();
        const std::string part = lowerCase(filter_);
        for (int j : order_)
            if (part.empty() || lowerNames_[j].find(part) != std::string::npos) rows_.push_back(j);
    }

    void drawFilter(ToolContext& ctx) {
        ImGui::SetNextItemWidth(-1);
        if (focusFilter_) {
            ImGui::SetKeyboardFocusHere();
            focusFilter_ = false;
        }
        ImGui::InputTextWithHint("##filter", "filter joints by name (ctrl+f)", &filter_);
        ctx.probe.item("filter");
        refilter();
    }

    void drawList(ToolContext& ctx, int active) {
        Document& doc = ctx.document;
        const Skeleton& s = character_->skeleton;
        const ImGuiStyle& style = ImGui::GetStyle();
        const float rowHeight = ImGui::GetTextLineHeightWithSpacing();

        // As tall as the space left once the sliders below (up to three joints' worth; more
        // scroll the panel) and the sections after this one have theirs; never taller than
        // the rows, never shorter than six of them.
        const std::size_t selectedCount = selectedJoints(ctx).size();
        const float sliders = selectedCount == 0
                                  ? 2 * ImGui::GetTextLineHeightWithSpacing()
                                  : float(std::min<std::size_t>(selectedCount, 3)) * 4 * ImGui::GetFrameHeightWithSpacing();
        const float chrome = 2 * style.WindowPadding.y + style.ItemSpacing.y;
        const float rowsHeight = float(std::max<std::size_t>(rows_.size(), 1)) * rowHeight + chrome;
        const float space = ImGui::GetContentRegionAvail().y - ctx.spaceBelow - sliders - style.ItemSpacing.y;
        const float listHeight = std::clamp(space, std::min(rowsHeight, 6 * rowHeight + chrome), rowsHeight);

        // A selection made elsewhere scrolls into view, and so does the selection when the
        // filter changes the rows; a click in the list does not scroll it.
        const std::vector<JointRef>& selection = doc.selection().joints();
        int scrollTo = -1;
        if (selection != seenSelection_ || keepSelectionInView_) {
            if ((!clickedInList_ || keepSelectionInView_) && !selection.empty() && selection.back().instance == active) {
                const auto it = std::find(rows_.begin(), rows_.end(), selection.back().joint);
                if (it != rows_.end()) scrollTo = int(it - rows_.begin());
            }
            seenSelection_ = selection;
            keepSelectionInView_ = false;
        }
        clickedInList_ = false;

        ImGui::BeginChild("joint list", ImVec2(0, listHeight), true);
        if (scrollTo >= 0) {
            const float y = float(scrollTo) * rowHeight, top = ImGui::GetScrollY(), height = ImGui::GetWindowHeight();
            if (y < top || y + rowHeight > top + height - 8.0f) ImGui::SetScrollY(std::max(0.0f, y - 0.5f * (height - rowHeight)));
        }
        const float x0 = ImGui::GetCursorPosX();
        // Deep chains indent no further than half the list's width: past that a step tells nothing.
        const int deepest = std::max(1, int(0.5f * ImGui::GetContentRegionAvail().x / kIndent));
        ImGuiListClipper clipper;
        clipper.Begin(int(rows_.size()), rowHeight);
        if (scrollTo >= 0) clipper.ForceDisplayRangeByIndices(scrollTo, scrollTo + 1);
        while (clipper.Step()) {
            for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
                const int j = rows_[r];
                const std::string& name = s.joint(j).name;
                ImGui::SetCursorPosX(x0 + kIndent * float(std::min(depth_[j], deepest)));
                ImGui::PushID(j);
                if (ImGui::Selectable(name.c_str(), doc.selection().contains({active, j}))) {
                    const ClickModifiers mods{(ctx.pressMods & GLFW_MOD_SHIFT) != 0, (ctx.pressMods & GLFW_MOD_CONTROL) != 0};
                    doc.selection().click({active, j}, mods, rows_);
                    clickedInList_ = true;
                }
                ImGui::PopID();
                ctx.probe.item("joint:" + name);
            }
        }
        ImGui::EndChild();
        ctx.probe.item("joint-list");
        ctx.probe.state("joint-rows", std::to_string(rows_.size()));
        if (rows_.empty()) ImGui::TextDisabled("no joint matches '%s'", filter_.c_str());
    }

    void drawSliders(ToolContext& ctx, int active) {
        Document& doc = ctx.document;
        const Skeleton& s = character_->skeleton;
        const std::vector<int> selected = selectedJoints(ctx);
        if (selected.empty()) {
            ImGui::TextDisabled("click a joint to show its angle sliders;\nshift- or ctrl-click for several");
            return;
        }
        for (int j : selected) {
            const JointRef ref{active, j};
            ImGui::PushID(j);
            ImGui::TextUnformatted(s.joint(j).name.c_str());
            ImGui::SameLine(ImGui::GetContentRegionAvail().x - 30);
            Vec3 e = angles(ctx, ref);
            const bool zero = ImGui::SmallButton("0");
            ctx.probe.item("button:zero:" + s.joint(j).name);
            if (zero) {
                doc.sealHistory();
                setAngles(ctx, ref, Vec3::Zero(), "Zero " + s.joint(j).name, 0);
                e = Vec3::Zero();
            }
            static const char* const kAxes[3] = {"X", "Y", "Z"};
            for (int axis = 0; axis < 3; ++axis) {
                ImGui::SetNextItemWidth(-20);
                float value = forDisplay(e[axis]);
                const bool changed = ImGui::SliderFloat(kAxes[axis], &value, -kPi, kPi, angleSliderFormat(value));
                // One drag (or one typed value) is one gesture, however many frames it lasts.
                if (ImGui::IsItemActivated()) {
                    doc.sealHistory();
                    gesture_ = doc.newGesture();
                }
                if (changed) {
                    e[axis] = value;
                    setAngles(ctx, ref, e, "Rotate " + s.joint(j).name, gesture_);
                }
                if (ImGui::IsItemDeactivated()) doc.sealHistory();
                ctx.probe.item("slider:" + s.joint(j).name + ":" + kAxes[axis]);
            }
            ImGui::PopID();
        }
    }

    // The angles the sliders show: the triple nearest the one last shown, so a slider never
    // jumps (y past pi/2) while it is dragged, and undo shows the values the user had set.
    Vec3 angles(const ToolContext& ctx, JointRef ref) const {
        const Instance& i = ctx.document.instance(ref.instance);
        const auto it = hints_.find({ref.instance, ref.joint});
        return jointEuler(i.character().skeleton, i.pose(), ref.joint, it == hints_.end() ? Vec3::Zero() : it->second);
    }

    void setAngles(ToolContext& ctx, JointRef ref, const Vec3& e, std::string label, std::uint64_t gesture) {
        const Instance& i = ctx.document.instance(ref.instance);
        Pose pose = i.pose();  // one joint changes; setJointEuler works on a pose
        setJointEuler(i.character().skeleton, pose, ref.joint, e);
        hints_[{ref.instance, ref.joint}] = e;
        ctx.document.perform(PoseEdit::oneJoint(ctx.document, ref, pose[ref.joint], std::move(label), gesture));
    }

    void resetPose(ToolContext& ctx) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0) return;
        doc.sealHistory();
        doc.perform(PoseEdit::toPose(doc, active, Pose::rest(doc.instance(active).character().skeleton), "Reset pose"));
        doc.sealHistory();
    }

    const Character* character_ = nullptr;
    std::uint64_t sceneRevision_ = 0;
    std::vector<int> order_;  // the active instance's joints, depth first
    std::vector<int> depth_;
    std::vector<std::string> lowerNames_;
    std::string filter_, filteredFor_;
    bool listChanged_ = true;  // the rows must be filtered again
    std::vector<int> rows_;  // order_ narrowed by the filter
    bool focusFilter_ = false;
    std::vector<JointRef> seenSelection_;
    bool clickedInList_ = false;
    bool keepSelectionInView_ = false;
    std::uint64_t gesture_ = 0;
    std::map<std::pair<int, int>, Vec3> hints_;  // (instance, joint) -> the angles last set
};

}  // namespace

std::unique_ptr<Tool> makeJointsTool() { return std::make_unique<JointsTool>(); }

}  // namespace marionette::app
