// What the 3D view shows and how: mesh, skeleton or both (the skeleton as an x-ray over the
// shaded mesh, as `render --with-skeleton`), world axes, floor, flat or smooth shading, and
// the skinning method every pane uses (from the method table) on the CPU or the GPU. Only
// view options change here: nothing in the document, nothing to undo.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/tools/tool.hpp"

namespace marionette::app {

namespace {

enum Action { ToggleSkeleton, ToggleXray, ToggleAxes, ToggleFloor, ToggleSmooth, Frame, NextMethod };

const KeyBinding kKeys[] = {
    {GLFW_KEY_S, 0, ToggleSkeleton, "s", "switch between skeleton and mesh"},
    {GLFW_KEY_X, 0, ToggleXray, "x", "skeleton over the mesh (x-ray) on/off"},
    {GLFW_KEY_A, 0, ToggleAxes, "a", "show or hide the world axes"},
    {GLFW_KEY_G, 0, ToggleFloor, "g", "show or hide the floor grid"},
    {GLFW_KEY_N, 0, ToggleSmooth, "n", "flat <-> smooth shading"},
    {GLFW_KEY_F, 0, Frame, "f", "frame the scene"},
    {GLFW_KEY_D, 0, NextMethod, "d", "next skinning method (linear blend, dual quaternion, ...)"},
};

// What the view shows, as one choice.
enum class Shown { Mesh, Skeleton, Both };

Shown shown(const render::ViewOptions& v) {
    if (v.showMesh && v.showSkeleton) return Shown::Both;
    return v.showSkeleton ? Shown::Skeleton : Shown::Mesh;
}

void show(render::ViewOptions& v, Shown s) {
    v.showMesh = s != Shown::Skeleton;
    v.showSkeleton = s != Shown::Mesh;
}

class DisplayTool final : public Tool {
public:
    const char* name() const override { return "View"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }

    void onKey(ToolContext& ctx, int action) override {
        render::ViewOptions& v = ctx.view;
        switch (action) {
            // The assignment's s: skeleton <-> mesh; from the x-ray view, the skeleton alone.
            case ToggleSkeleton: show(v, shown(v) == Shown::Skeleton ? Shown::Mesh : Shown::Skeleton); break;
            case ToggleXray: show(v, shown(v) == Shown::Both ? Shown::Mesh : Shown::Both); break;
            case ToggleAxes: v.showAxes = !v.showAxes; break;
            case ToggleFloor: v.showFloor = !v.showFloor; break;
            case ToggleSmooth:
                v.shading = v.shading == render::Shading::Flat ? render::Shading::Smooth : render::Shading::Flat;
                break;
            case Frame: ctx.frameScene(); break;
            case NextMethod: {
                const auto methods = skinningMethods();
                const SkinningMethod* now = currentMethod(ctx);
                std::size_t i = 0;
                while (i < methods.size() && methods[i] != now) ++i;
                v.methodOverride = methods[(i + 1) % methods.size()];
                break;
            }
        }
    }

    void update(ToolContext& ctx) override {
        const Shown s = shown(ctx.view);
        ctx.probe.state("view", s == Shown::Both ? "both" : s == Shown::Skeleton ? "skeleton" : "mesh");
        ctx.probe.state("axes", ctx.view.showAxes ? "on" : "off");
        const SkinningMethod* m = currentMethod(ctx);
        ctx.probe.state("skinning", m ? m->id : "per-instance");
        ctx.probe.state("device", ctx.view.skinningDevice == render::SkinningDevice::Gpu ? "gpu" : "cpu");
    }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        render::ViewOptions& v = ctx.view;
        if (menu == Menu::View) {
            const Shown s = shown(v);
            if (ImGui::MenuItem("Mesh", nullptr, s == Shown::Mesh)) show(v, Shown::Mesh);
            if (ImGui::MenuItem("Skeleton", "s", s == Shown::Skeleton)) show(v, Shown::Skeleton);
            if (ImGui::MenuItem("Skeleton over the mesh (x-ray)", "x", s == Shown::Both)) show(v, Shown::Both);
            ImGui::Separator();
            ImGui::MenuItem("World axes", "a", &v.showAxes);
            ImGui::MenuItem("Floor grid", "g", &v.showFloor);
            bool smooth = v.shading == render::Shading::Smooth;
            if (ImGui::MenuItem("Smooth shading", "n", &smooth))
                v.shading = smooth ? render::Shading::Smooth : render::Shading::Flat;
            ImGui::Separator();
            if (ImGui::MenuItem("Frame the scene", "f")) ctx.frameScene();
        }
        if (menu == Menu::Skinning) {
            // The method table, as it is: a new method appears here without a line of UI.
            const SkinningMethod* current = currentMethod(ctx);
            if (ctx.document.instanceCount() > 1 &&
                ImGui::MenuItem("Each instance's own method", nullptr, v.methodOverride == nullptr))
                v.methodOverride = nullptr;
            for (const SkinningMethod* m : skinningMethods()) {
                if (ImGui::MenuItem(m->label, nullptr, m == current)) v.methodOverride = m;
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m->summary);
                ctx.probe.item(std::string("method:") + m->id);
            }
            ImGui::TextDisabled("d: the next one");
            ImGui::Separator();
            const bool gpu = v.skinningDevice == render::SkinningDevice::Gpu;
            if (ImGui::MenuItem("Skin on the CPU", nullptr, !gpu)) v.skinningDevice = render::SkinningDevice::Cpu;
            if (ImGui::MenuItem("Skin on the GPU (vertex shader)", nullptr, gpu)) v.skinningDevice = render::SkinningDevice::Gpu;
        }
    }

    void drawPanel(ToolContext& ctx) override {
        render::ViewOptions& v = ctx.view;
        int s = int(shown(v));
        bool changed = ImGui::RadioButton("Mesh", &s, int(Shown::Mesh));
        ImGui::SameLine();
        changed |= ImGui::RadioButton("Skeleton (s)", &s, int(Shown::Skeleton));
        ImGui::SameLine();
        changed |= ImGui::RadioButton("Both (x)", &s, int(Shown::Both));
        if (changed) show(v, Shown(s));
        ImGui::Checkbox("Axes (a)", &v.showAxes);
        ImGui::SameLine();
        ImGui::Checkbox("Floor (g)", &v.showFloor);
        bool smooth = v.shading == render::Shading::Smooth;
        ImGui::SameLine();
        if (ImGui::Checkbox("Smooth (n)", &smooth)) v.shading = smooth ? render::Shading::Smooth : render::Shading::Flat;

        ImGui::TextUnformatted("Skinning (d)");
        const SkinningMethod* current = currentMethod(ctx);
        for (const SkinningMethod* m : skinningMethods()) {
            ImGui::SameLine();
            if (ImGui::RadioButton(m->shortLabel, m == current)) v.methodOverride = m;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m->summary);
        }
        bool gpu = v.skinningDevice == render::SkinningDevice::Gpu;
        if (ImGui::Checkbox("Skin on the GPU", &gpu))
            v.skinningDevice = gpu ? render::SkinningDevice::Gpu : render::SkinningDevice::Cpu;
        ImGui::SameLine();
        if (ImGui::Button("Frame (f)")) ctx.frameScene();
    }

private:
    // The method the panes show: the override, or the active instance's own.
    static const SkinningMethod* currentMethod(const ToolContext& ctx) {
        if (ctx.view.methodOverride) return ctx.view.methodOverride;
        const int active = ctx.document.activeInstance();
        return active >= 0 ? ctx.document.instance(active).method : &defaultSkinningMethod();
    }
};

}  // namespace

std::unique_ptr<Tool> makeDisplayTool() { return std::make_unique<DisplayTool>(); }

}  // namespace marionette::app
