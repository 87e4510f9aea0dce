// The weight views: the mesh colored by any mode of the color-mode table (joint hues,
// a joint's weights as heat, dominant joint, influence count, ...) with its legend; automatic
// weights (bone heat) computed in the background for the active instance's character; and
// the file's weights beside the automatic ones, or the automatic ones alone.
//
// Automatic weights are a view, not an edit: the panes show a shadow scene, the document's
// instances with the automatic character in place of the file's, posed as the document's.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/auto_weights_job.hpp"
#include "app/tools/tool.hpp"
#include "core/weights/weight_agreement.hpp"
#include "render/color_modes.hpp"

namespace marionette::app {

namespace {

enum Action { NextColorMode };

const KeyBinding kKeys[] = {
    {GLFW_KEY_W, 0, NextColorMode, "w", "next weight coloring"},
};

void drawLegend(const render::Legend& legend) {
    if (legend.empty()) return;
    ImGui::TextUnformatted(legend.title.c_str());
    if (legend.continuous) {
        // A ramp: the stops as one bar, their labels under the ends.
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

class WeightsTool final : public Tool {
public:
    const char* name() const override { return "Weights"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }
    bool busy() const override { return job_.running(); }

    void onKey(ToolContext& ctx, int action) override {
        if (action != NextColorMode) return;
        const auto modes = render::colorModes();
        std::size_t i = 0;
        while (i < modes.size() && modes[i].mode != ctx.view.colorMode) ++i;
        ctx.view.colorMode = modes[(i + 1) % modes.size()].mode;
        open = true;
        reveal = true;  // show the legend of the coloring just picked
    }

    void update(ToolContext& ctx) override {
        collectResult(ctx);
        syncShadow(ctx);
        ctx.probe.state("colors", render::colorModeInfo(ctx.view.colorMode).id);
        ctx.probe.state("weights", !available(ctx) ? "file" : compare_ ? "compare" : useAutomatic_ ? "automatic" : "file");
    }

    void layoutPanes(ToolContext& ctx, std::vector<PaneSpec>& panes) override {
        if (!available(ctx) || !(compare_ || useAutomatic_)) return;
        std::vector<PaneSpec> out;
        for (const PaneSpec& p : panes) {
            if (p.scene != &ctx.document.scene()) {
                out.push_back(p);
                continue;
            }
            if (compare_) out.push_back({p.scene, p.method, joined(p.caption, "file weights")});
            out.push_back({&shadow_, p.method, joined(p.caption, "automatic weights")});
        }
        panes = std::move(out);
    }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        if (menu != Menu::Weights) return;
        for (const auto& mode : render::colorModes()) {
            if (ImGui::MenuItem(mode.label, nullptr, ctx.view.colorMode == mode.mode)) {
                ctx.view.colorMode = mode.mode;
                reveal = true;
            }
            ctx.probe.item(std::string("colors:") + mode.id);
        }
        ImGui::TextDisabled("w: the next one");
        ImGui::Separator();
        if (ImGui::MenuItem("Compute automatic weights (bone heat)", nullptr, false, !job_.running())) start(ctx);
        ctx.probe.item("menu:auto-weights");
        ImGui::MenuItem("Compare: file | automatic", nullptr, &compare_, available(ctx));
    }

    void drawPanel(ToolContext& ctx) override {
        render::ViewOptions& v = ctx.view;
        ImGui::SetNextItemWidth(-1);
        if (ImGui::BeginCombo("##colors", render::colorModeInfo(v.colorMode).label)) {
            for (const auto& mode : render::colorModes())
                if (ImGui::Selectable(mode.label, mode.mode == v.colorMode)) v.colorMode = mode.mode;
            ImGui::EndCombo();
        }
        if (v.colorMode == render::ColorMode::WeightHeat && ctx.document.selection().empty())
            ImGui::TextDisabled("select a joint to see its weights");
        // The legend describes the weights on screen: the last pane's.
        if (!ctx.panes.empty() && !ctx.panes.back().scene().empty()) {
            const PaneView& last = ctx.panes.back();
            drawLegend(render::legendFor(last.scene().instances.front().character(), v.colorMode, v.effectiveHeatJoint(0)));
        }

        ImGui::Separator();
        if (job_.running()) {
            ImGui::ProgressBar(job_.progress(), ImVec2(-1, 0), "computing bone heat weights");
        } else {
            if (ImGui::Button("Compute automatic weights")) start(ctx);
            ctx.probe.item("button:auto-weights");
        }
        if (available(ctx)) {
            int source = useAutomatic_ ? 1 : 0;
            bool changed = ImGui::RadioButton("File weights", &source, 0);
            ImGui::SameLine();
            changed |= ImGui::RadioButton("Automatic", &source, 1);
            if (changed) useAutomatic_ = source == 1;
            ImGui::Checkbox("Side by side: file | automatic", &compare_);
            for (const auto& note : notes_) ImGui::TextWrapped("- %s", note.c_str());
        }
    }

private:
    static std::string joined(const std::string& a, const std::string& b) { return a.empty() ? b : a + ", " + b; }

    // Automatic weights exist for a character the document still shows.
    bool available(const ToolContext& ctx) const {
        const CharacterPtr source = source_.lock();
        if (!source || !automatic_) return false;
        for (const Instance& i : ctx.document.scene().instances)
            if (i.characterPtr() == source) return true;
        return false;
    }

    void start(ToolContext& ctx) {
        const int active = ctx.document.activeInstance();
        if (active < 0) return;
        job_.start(ctx.document.instance(active).characterPtr());
        ctx.status.info("computing automatic weights for " + ctx.document.instance(active).character().name + "...");
    }

    void collectResult(ToolContext& ctx) {
        auto result = job_.takeResult();
        if (!result) return;
        if (!result->error.empty()) {
            ctx.status.error("automatic weights: " + result->error);
            return;
        }
        const Character& file = *result->character;
        auto withWeights = std::make_shared<Character>(file);
        withWeights->weights = std::move(result->weights);
        withWeights->warnings.clear();
        try {
            validateCharacter(*withWeights, "automatic weights");
        } catch (const std::exception& e) {
            ctx.status.error(e.what());
            return;
        }
        const WeightAgreement agreement = compareWeights(file.weights, withWeights->weights);
        source_ = result->character;
        automatic_ = std::move(withWeights);
        notes_ = std::move(result->notes);
        compare_ = true;
        shadowFor_ = 0;
        char summary[256];
        std::snprintf(summary, sizeof summary,
                      "automatic weights in %.2f s: the dominant joint agrees with the file's at %.1f%% of the "
                      "vertices; mean row difference %.3f. Left: file weights, right: automatic.",
                      result->seconds, 100.0 * agreement.dominantJointAgreement, agreement.meanRowDistance);
        ctx.status.info(summary);
    }

    // The shadow scene: the document's instances, the automatic character in place of the
    // file's, each posed as its document instance (copied only when that pose changed).
    void syncShadow(ToolContext& ctx) {
        if (!available(ctx)) return;
        const Scene& scene = ctx.document.scene();
        const CharacterPtr source = source_.lock();
        if (shadowFor_ != ctx.document.sceneRevision()) {
            shadow_.instances.clear();
            for (const Instance& i : scene.instances) {
                Instance& s = shadow_.instances.emplace_back(i.characterPtr() == source ? automatic_ : i.characterPtr(), i.name);
                s.placement = i.placement;
                s.method = i.method;
                s.visible = i.visible;
                s.animation = i.animation;
            }
            poseRevisions_.assign(scene.instances.size(), 0);
            shadowFor_ = ctx.document.sceneRevision();
        }
        for (std::size_t k = 0; k < scene.instances.size(); ++k) {
            const Instance& i = scene.instances[k];
            Instance& s = shadow_.instances[k];
            if (poseRevisions_[k] != i.poseRevision()) {
                s.setPose(i.pose());
                poseRevisions_[k] = i.poseRevision();
            }
            // Outliner edits change these without changing the list of instances.
            s.placement = i.placement;
            s.method = i.method;
            s.visible = i.visible;
        }
    }

    AutoWeightsJob job_;
    std::weak_ptr<const Character> source_;  // what the automatic weights were computed for
    CharacterPtr automatic_;                 // source_ with automatic weights
    std::vector<std::string> notes_;
    bool compare_ = false;
    bool useAutomatic_ = false;
    Scene shadow_;
    std::uint64_t shadowFor_ = 0;  // the document's scene revision the shadow was built for
    std::vector<std::uint64_t> poseRevisions_;
};

}  // namespace

std::unique_ptr<Tool> makeWeightsTool() { return std::make_unique<WeightsTool>(); }

}  // namespace marionette::app
