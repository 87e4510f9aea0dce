// The split view: the same scene, pose and camera side by side under 2 to 4 skinning
// methods of the method table (LBS | DQS by default), each pane labeled with its method.
// It splits whatever panes the other tools laid out (file | automatic weights become
// LBS file | DQS file over LBS automatic | DQS automatic).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "app/tools/tool.hpp"

namespace marionette::app {

namespace {

enum Action { Toggle };

const KeyBinding kKeys[] = {
    {GLFW_KEY_V, 0, Toggle, "v", "split view: the chosen skinning methods side by side"},
};

constexpr std::size_t kMaxPanes = 4;

class SplitViewTool final : public Tool {
public:
    SplitViewTool() {
        for (const SkinningMethod* m : skinningMethods().first(std::min<std::size_t>(2, skinningMethods().size())))
            methods_.push_back(m);
    }

    const char* name() const override { return "Split view"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }
    void onKey(ToolContext&, int action) override {
        if (action == Toggle) on_ = !on_;
    }

    void layoutPanes(ToolContext& ctx, std::vector<PaneSpec>& panes) override {
        ctx.probe.state("split", on_ ? joinedIds() : "-");
        if (!on_ || methods_.size() < 2) return;
        std::vector<PaneSpec> out;
        for (const PaneSpec& p : panes)
            for (const SkinningMethod* m : methods_)
                if (out.size() < kMaxPanes) out.push_back({p.scene, m, p.caption});
        panes = std::move(out);
    }

    void drawMenu(ToolContext&, Menu menu) override {
        if (menu != Menu::Skinning) return;
        ImGui::Separator();
        ImGui::MenuItem(("Split view: " + joinedLabels()).c_str(), "v", &on_, methods_.size() >= 2);
    }

    void drawPanel(ToolContext& ctx) override {
        ImGui::Checkbox("Side by side (v)", &on_);
        ImGui::TextDisabled("methods, in pane order (2 to %d):", int(kMaxPanes));
        for (const SkinningMethod* m : skinningMethods()) {
            const auto it = std::find(methods_.begin(), methods_.end(), m);
            bool chosen = it != methods_.end();
            const bool full = !chosen && methods_.size() >= kMaxPanes;
            ImGui::BeginDisabled(full);
            if (ImGui::Checkbox(m->label, &chosen)) {
                if (chosen) methods_.push_back(m);
                else methods_.erase(it);
            }
            ImGui::EndDisabled();
            ctx.probe.item(std::string("split:") + m->id);
        }
        if (methods_.size() < 2) ImGui::TextDisabled("choose at least two");
    }

private:
    std::string joinedIds() const {
        std::string s;
        for (const SkinningMethod* m : methods_) {
            if (!s.empty()) s += ',';
            s += m->id;
        }
        return s;
    }
    std::string joinedLabels() const {
        std::string s;
        for (const SkinningMethod* m : methods_) {
            if (!s.empty()) s += " | ";
            s += m->shortLabel;
        }
        return s;
    }

    bool on_ = false;
    std::vector<const SkinningMethod*> methods_;  // pane order
};

}  // namespace

std::unique_ptr<Tool> makeSplitViewTool() { return std::make_unique<SplitViewTool>(); }

}  // namespace marionette::app
