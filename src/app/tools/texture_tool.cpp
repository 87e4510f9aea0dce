// Textures on or off in every pane (key `t`, View > Textures): the base color textures and
// factors of glTF, Assimp and OBJ materials, and the built-ins' cloth, against the plain
// clay color that shows the shape alone (as `render --no-textures`). A view option only:
// nothing in the document, nothing to undo.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/tools/tool.hpp"

namespace marionette::app {

namespace {

enum Action { ToggleTextures };

const KeyBinding kKeys[] = {
    {GLFW_KEY_T, 0, ToggleTextures, "t", "textures and material colors on/off"},
};

class TextureTool final : public Tool {
public:
    const char* name() const override { return "Textures"; }
    PanelPlace panelPlace() const override { return PanelPlace::None; }
    std::span<const KeyBinding> keys() const override { return kKeys; }

    void onKey(ToolContext& ctx, int action) override {
        if (action == ToggleTextures) ctx.view.showTextures = !ctx.view.showTextures;
    }

    void update(ToolContext& ctx) override { ctx.probe.state("textures", ctx.view.showTextures ? "on" : "off"); }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        if (menu == Menu::View) ImGui::MenuItem("Textures and material colors", "t", &ctx.view.showTextures);
    }
};

}  // namespace

std::unique_ptr<Tool> makeTextureTool() { return std::make_unique<TextureTool>(); }

}  // namespace marionette::app
