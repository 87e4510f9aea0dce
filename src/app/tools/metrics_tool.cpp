// Live artifact metrics: how much the active instance's skinning distorts its rest mesh in
// the current pose, under the method its first pane draws it with (and its correctives),
// measured by the same core functions as `marionette metrics` (core/metrics), so the two
// agree: volume change of the closed parts, edge strain max/mean/p95, triangle area change
// max/mean/p95, and the joint region whose volume changed most.
//
// Measuring Model1 (13,336 vertices) takes milliseconds a pose (the panel says how long; the
// numbers are in docs/deformers.md), after building the character's rest basis once, which
// takes a few hundred: cheap next to a frame but not free, so it runs only while the
// window is open, again only when the pose, the method or the correctives change, and at
// most every kMinInterval during a drag (the last pose of a drag is always measured: the
// tool asks for frames until it has been).
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <cstdio>

#include "app/tools/tool.hpp"
#include "core/metrics/deformation_metrics.hpp"

namespace marionette::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kMinInterval = std::chrono::milliseconds(100);

std::string fraction(double f) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", f);
    return text;
}

std::string percent(double f, bool sign) {
    char text[32];
    std::snprintf(text, sizeof text, sign ? "%+.2f%%" : "%.2f%%", 100.0 * f);
    return text;
}

class MetricsTool final : public Tool {
public:
    // A window of its own, opened from the Tools menu: the side panel has no room left for
    // one more section without cutting the joint list short.
    MetricsTool() { open = false; }
    const char* name() const override { return "Metrics"; }
    PanelPlace panelPlace() const override { return PanelPlace::Window; }

    bool busy() const override { return shown_ && stale_; }

    void update(ToolContext&) override {
        // Set again by drawPanel if the window is still open this frame.
        shown_ = false;
    }

    void drawPanel(ToolContext& ctx) override {
        shown_ = true;
        const int active = ctx.document.activeInstance();
        if (active < 0 || ctx.panes.empty()) {
            ImGui::TextDisabled("nothing to measure");
            return;
        }
        const Instance& instance = ctx.document.instance(active);
        if (!instance.character().hasMesh()) {
            ImGui::TextDisabled("%s has no mesh to measure", instance.character().name.c_str());
            return;
        }
        // The method the (first) pane draws the instance with: the split view's first, or its own.
        const SkinningMethod& method = ctx.panes.front().methodFor(instance);
        const Key key{&instance.character(), instance.poseRevision(), &method};
        stale_ = !(key == measured_);
        if (stale_ && Clock::now() - lastMeasure_ >= kMinInterval) measure(instance, method, key);
        if (!result_) return;
        show(ctx, instance.character(), method);
    }

private:
    struct Key {
        const Character* character = nullptr;
        std::uint64_t revision = 0;
        const SkinningMethod* method = nullptr;
        bool operator==(const Key&) const = default;
    };

    void measure(const Instance& instance, const SkinningMethod& method, const Key& key) {
        // The basis (edges, regions and their cuts at rest) is built once per character and
        // cached on it: timed apart, so the panel says what each new pose costs.
        const Clock::time_point start = Clock::now();
        basis_ = metricsBasis(instance.character());
        const Clock::time_point built = Clock::now();
        if (basisOf_ != &instance.character()) {
            basisMilliseconds_ = std::chrono::duration<double, std::milli>(built - start).count();
            basisOf_ = &instance.character();
        }
        result_ = basis_->measure(instance.positions(method));
        lastMeasure_ = Clock::now();
        milliseconds_ = std::chrono::duration<double, std::milli>(lastMeasure_ - built).count();
        measured_ = key;
        measured_psd_ = instance.correctives() != nullptr;
        stale_ = false;
        worst_ = -1;
        for (std::size_t i = 0; i < result_->regions.size(); ++i)
            if (worst_ < 0 || std::abs(result_->regions[i].change()) > std::abs(result_->regions[worst_].change()))
                worst_ = int(i);
    }

    void show(ToolContext& ctx, const Character& c, const SkinningMethod& method) {
        const DeformationMetrics& m = *result_;
        const MeshParts& parts = basis_->parts();
        const bool hasVolume = parts.closedCount() > 0;
        ImGui::Text("%s%s, this pose against rest", method.shortLabel, measured_psd_ ? " + PSD" : "");
        if (!hasVolume) ImGui::TextDisabled("volume: no closed part to measure");
        else {
            ImGui::Text("volume change  %s", percent(m.volumeChange(), true).c_str());
            if (!parts.allClosed())
                ImGui::TextDisabled("(of the %d closed parts of %d)", parts.closedCount(), parts.partCount());
        }
        if (ImGui::BeginTable("metrics", 4, ImGuiTableFlags_SizingFixedFit)) {
            for (const char* h : {"", "max", "mean", "p95"}) ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            row("edge strain", m.strain);
            row("area change", m.areaChange);
            ImGui::EndTable();
        }
        std::string worstLabel = "-";
        if (worst_ >= 0) {
            const RegionVolume& r = m.regions[worst_];
            worstLabel = c.skeleton.joint(r.joint).name;
            ImGui::Text("worst region   %s %s", worstLabel.c_str(), percent(r.change(), true).c_str());
        }
        ImGui::TextDisabled("measured in %.1f ms (the rest basis: %.0f ms, once)", milliseconds_, basisMilliseconds_);

        ctx.probe.state("metrics:method", method.id);
        ctx.probe.state("metrics:volume-change", hasVolume ? fraction(m.volumeChange()) : "n/a");
        ctx.probe.state("metrics:strain", fraction(m.strain.max) + " " + fraction(m.strain.mean) + " " + fraction(m.strain.p95));
        ctx.probe.state("metrics:area", fraction(m.areaChange.max) + " " + fraction(m.areaChange.mean) + " " +
                                            fraction(m.areaChange.p95));
        ctx.probe.state("metrics:worst-region",
                        worst_ >= 0 ? worstLabel + " " + fraction(m.regions[worst_].change()) : std::string("-"));
        ctx.probe.state("metrics:ms", fraction(milliseconds_));
        ctx.probe.state("metrics:basis-ms", fraction(basisMilliseconds_));
        ctx.probe.state("metrics:revision", std::to_string(measured_.revision));
    }

    static void row(const char* name, const Spread& s) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        for (double v : {s.max, s.mean, s.p95}) {
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(percent(v, false).c_str());
        }
    }

    bool shown_ = false, stale_ = false, measured_psd_ = false;
    Key measured_;
    std::shared_ptr<const MetricsBasis> basis_;
    std::optional<DeformationMetrics> result_;
    int worst_ = -1;
    double milliseconds_ = 0, basisMilliseconds_ = 0;
    const Character* basisOf_ = nullptr;
    Clock::time_point lastMeasure_{};
};

}  // namespace

std::unique_ptr<Tool> makeMetricsTool() { return std::make_unique<MetricsTool>(); }

}  // namespace marionette::app
