#include "app/ui_probe.hpp"

#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "core/io/atomic_file.hpp"

namespace marionette::app {

UiProbe::UiProbe() {
    if (const char* p = std::getenv("MARIONETTE_VIEWER_PROBE")) path_ = p;
}

void UiProbe::beginFrame() { frame_.clear(); }

void UiProbe::item(const std::string& name) {
    if (!enabled()) return;
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    char rect[96];
    std::snprintf(rect, sizeof rect, " %d %d %d %d\n", int(a.x), int(a.y), int(b.x), int(b.y));
    frame_ += "item " + name + rect;
}

void UiProbe::state(const std::string& key, const std::string& value) {
    if (enabled()) frame_ += "state " + key + " " + value + "\n";
}

void UiProbe::endFrame() {
    if (!enabled() || frame_ == written_) return;
    try {
        writeFileAtomically(path_, frame_);
        written_ = frame_;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "viewer probe: %s\n", e.what());
        path_.clear();  // say it once, then stop trying
    }
}

}  // namespace marionette::app
