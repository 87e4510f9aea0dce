// The scene: an outliner of the instances (select, rename, hide, duplicate, delete, add
// another model), the active instance's placement (number fields, and a move gizmo in the
// view: drag an axis), its skinning method and color; the scene's key light (sliders, or alt+drag
// in the view), its shadows (h) and reflection (m); File > Open scene and Save scene.
// Every change is a document command, so every change can be undone.
//
// The joint list and sliders (joints_tool.cpp) act on the active instance, which the
// outliner selects. The scene's light, shadows and reflection are the document's (a scene
// file stores them); the floor switch and the camera are the view's, and Save scene
// writes them as they are.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "app/document/scene_commands.hpp"
#include "app/file_dialog.hpp"
#include "app/tools/tool.hpp"
#include "core/io/asset_cache.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/scene/scene_loader.hpp"
#include "core/scene/scene_bounds.hpp"
#include "render/scene_view.hpp"

namespace marionette::app {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDegrees = 180.0f / kPi;

enum Action { ToggleShadows, ToggleReflection };

const KeyBinding kKeys[] = {
    {GLFW_KEY_H, 0, ToggleShadows, "h", "shadows on the floor on/off"},
    {GLFW_KEY_M, 0, ToggleReflection, "m", "the floor's reflection on/off"},
};

// The scene's settings (light, shadows, reflection) before and after an edit; a light
// dragged over many frames is one edit.
class SceneSettingsCommand final : public Command {
public:
    SceneSettingsCommand(std::string label, const Document& document, SceneSettings after, std::uint64_t gesture = 0)
        : label_(std::move(label)), before_(document.scene().settings), after_(after), gesture_(gesture) {}
    std::string label() const override { return label_; }
    void apply(Document& document) override { document.settingsForEdit() = after_; }
    void revert(Document& document) override { document.settingsForEdit() = before_; }
    bool mergeWith(const Command& next) override {
        const auto* other = dynamic_cast<const SceneSettingsCommand*>(&next);
        if (!other || gesture_ == 0 || other->gesture_ != gesture_) return false;
        after_ = other->after_;
        return true;
    }
    bool changesNothing() const override { return before_ == after_; }

private:
    std::string label_;
    SceneSettings before_, after_;
    std::uint64_t gesture_;
};

// An instance's own color (or none: the material's), before and after; a drag in the
// color picker is one edit.
class InstanceColorCommand final : public Command {
public:
    InstanceColorCommand(const Document& document, int instance, std::optional<Vec3> after, std::uint64_t gesture)
        : instance_(instance), before_(document.instance(instance).color), after_(after), gesture_(gesture),
          name_(document.instance(instance).name) {}
    std::string label() const override { return "Color " + name_; }
    void apply(Document& document) override { document.instanceForEdit(instance_).color = after_; }
    void revert(Document& document) override { document.instanceForEdit(instance_).color = before_; }
    bool mergeWith(const Command& next) override {
        const auto* other = dynamic_cast<const InstanceColorCommand*>(&next);
        if (!other || gesture_ == 0 || other->gesture_ != gesture_ || other->instance_ != instance_) return false;
        after_ = other->after_;
        return true;
    }
    bool changesNothing() const override { return before_ == after_; }

private:
    int instance_;
    std::optional<Vec3> before_, after_;
    std::uint64_t gesture_;
    std::string name_;
};

// The key light as two angles: where it comes from (azimuth about +Y, 0 from +Z) and how
// high (elevation above the floor), degrees.
struct LightAngles {
    float azimuth, elevation;
};
LightAngles anglesOf(const Vec3& direction) {
    const Vec3 towards = -direction.normalized();
    return {std::atan2(towards.x(), towards.z()) * kDegrees, std::asin(std::clamp(towards.y(), -1.0f, 1.0f)) * kDegrees};
}
Vec3 directionOf(const LightAngles& a) {
    const float az = a.azimuth / kDegrees, el = a.elevation / kDegrees;
    return -Vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

// The distance from p to the segment ab, in the plane.
float distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const float t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0f, 1.0f) : 0.0f;
    return (a + t * ab - p).norm();
}

// Where along the line (origin, axis) the ray passes closest: the parameter on the line.
std::optional<float> closestOnAxis(const Ray& ray, const Vec3& origin, const Vec3& axis) {
    const Vec3 w = origin - ray.origin;
    const float b = axis.dot(ray.direction), d = axis.dot(w), e = ray.direction.dot(w);
    const float denominator = 1.0f - b * b;
    if (denominator < 1e-6f) return std::nullopt;  // looking along the axis
    return (b * e - d) / denominator;
}

class SceneTool final : public Tool {
public:
    const char* name() const override { return "Scene"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }

    void onKey(ToolContext& ctx, int action) override {
        SceneSettings s = ctx.document.scene().settings;
        if (action == ToggleShadows) s.shadows = !s.shadows;
        if (action == ToggleReflection) s.reflection = !s.reflection;
        editSettings(ctx, s, action == ToggleShadows ? (s.shadows ? "Shadows on" : "Shadows off")
                                                     : (s.reflection ? "Reflection on" : "Reflection off"));
    }

    void update(ToolContext& ctx) override {
        // The document's light, shadows and reflection are what every pane shows.
        const SceneSettings& s = ctx.document.scene().settings;
        ctx.view.showShadows = s.shadows;
        ctx.view.showReflection = s.reflection;
        ctx.view.keyLightDirection = s.lightDirection;
        // A scene of several instances opens with the outliner in view.
        if (ctx.document.sceneRevision() != seenRevision_) {
            if (ctx.document.instanceCount() > 1 && seenRevision_ == 0) reveal = true;
            seenRevision_ = ctx.document.sceneRevision();
        }
        if (dialog_.isOpen() || dialogShown_) {
            dialogShown_ = dialog_.isOpen();
            if (auto path = dialog_.draw()) onFileChosen(ctx, *path);
        }
        reportState(ctx);
    }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        if (menu == Menu::File) {
            ImGui::Separator();
            if (ImGui::MenuItem("Open scene...")) openDialog(FileDialogPurpose::OpenScene, scenePath_);
            ctx.probe.item("menu:open-scene");
            if (ImGui::MenuItem("Save scene...")) openDialog(FileDialogPurpose::SaveScene, scenePath_);
            ctx.probe.item("menu:save-scene");
            if (ImGui::MenuItem("Add a model to the scene...")) openDialog(FileDialogPurpose::AddModel, "");
        }
        if (menu == Menu::View) {
            const SceneSettings& s = ctx.document.scene().settings;
            bool shadows = s.shadows, reflection = s.reflection;
            if (ImGui::MenuItem("Shadows on the floor", "h", &shadows)) onKey(ctx, ToggleShadows);
            if (ImGui::MenuItem("Reflection in the floor", "m", &reflection)) onKey(ctx, ToggleReflection);
        }
    }

    void drawPanel(ToolContext& ctx) override {
        drawOutliner(ctx);
        const int active = ctx.document.activeInstance();
        if (active >= 0) drawInstance(ctx, active);
        ImGui::Separator();
        drawLight(ctx);
    }

    bool onInput(ToolContext& ctx, const InputEvent& e) override {
        if (lightDrag_) return dragLight(ctx, e);
        if (axisDrag_) return dragAxis(ctx, e);
        if (e.kind != InputEvent::Button || !e.pressed || e.code != GLFW_MOUSE_BUTTON_LEFT) return false;
        const PaneView* pane = ctx.paneAt(e.x, e.y);
        if (!pane) return false;
        if (e.mods & GLFW_MOD_ALT) {  // alt+drag turns the light
            ctx.document.sealHistory();
            lightDrag_ = LightDrag{ctx.document.newGesture(), e.x, e.y, anglesOf(ctx.document.scene().settings.lightDirection)};
            return true;
        }
        if (e.mods == 0 && gizmoShown(ctx)) return startAxisDrag(ctx, *pane, e);
        return false;
    }

    void drawOverlay(ToolContext& ctx, const Overlay& overlay) override {
        if (lightDrag_) {  // where the light comes from, while it is turned
            const Bounds b = sceneRestBounds(ctx.document.scene());
            const Vec3 from = b.center() - b.radius() * 1.4f * ctx.document.scene().settings.lightDirection.normalized();
            overlay.line(b.center(), from, IM_COL32(255, 220, 120, 200), 2.0f);
            overlay.dot(from, 7.0f, IM_COL32(255, 220, 120, 255));
        }
        if (!gizmoShown(ctx) || &overlay.pane() != &ctx.panes.front()) return;
        const Gizmo g = gizmo(ctx, overlay.pane());
        if (const auto a = overlay.pane().toScreen(g.origin), b = overlay.pane().toScreen(g.origin + g.length * Vec3::UnitX());
            a && b) {  // where a test grabs the X handle: its middle
            ctx.probe.state("gizmo-x", std::to_string(int(0.5f * (a->x() + b->x()))));
            ctx.probe.state("gizmo-y", std::to_string(int(0.5f * (a->y() + b->y()))));
        }
        const unsigned colors[3] = {IM_COL32(230, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 130, 240, 255)};
        for (int axis = 0; axis < 3; ++axis) {
            const bool hot = axisDrag_ && axisDrag_->axis == axis;
            overlay.line(g.origin, g.origin + g.length * Vec3::Unit(axis), colors[axis], hot ? 4.0f : 2.5f);
            overlay.dot(g.origin + g.length * Vec3::Unit(axis), hot ? 6.0f : 4.5f, colors[axis]);
        }
        overlay.dot(g.origin, 3.0f, IM_COL32(240, 240, 240, 255));
    }

private:
    struct LightDrag {
        std::uint64_t gesture;
        double x0, y0;
        LightAngles start;
    };
    struct AxisDrag {
        std::uint64_t gesture;
        int instance, axis;
        Vec3 origin;       // the gizmo's origin when the drag began
        float start;       // the axis parameter under the cursor then
        Placement placement;
    };
    struct Gizmo {
        Vec3 origin;
        float length;
    };

    // ---- edits -------------------------------------------------------------------------

    void editSettings(ToolContext& ctx, const SceneSettings& after, const std::string& label, std::uint64_t gesture = 0) {
        if (gesture == 0) ctx.document.sealHistory();
        ctx.document.perform(std::make_unique<SceneSettingsCommand>(label, ctx.document, after, gesture));
        if (gesture == 0) ctx.document.sealHistory();
    }

    void editInstance(ToolContext& ctx, int i, const InstanceProperties& after, const std::string& label,
                      std::uint64_t gesture = 0) {
        if (gesture == 0) ctx.document.sealHistory();
        ctx.document.perform(std::make_unique<EditInstanceCommand>(label, ctx.document, i, after, gesture));
        if (gesture == 0) ctx.document.sealHistory();
    }

    // `instance` added after the others (or at `at`), a gap to the right of the scene.
    void addInstance(ToolContext& ctx, Instance instance, int at, bool besideTheScene) {
        Document& doc = ctx.document;
        if (besideTheScene && doc.instanceCount() > 0) {
            const Bounds scene = sceneRestBounds(doc.scene());
            instance.placement.position = Vec3::Zero();
            const Bounds own = restBounds(instance);
            const float gap = 0.25f * (own.max.x() - own.min.x());
            instance.placement.position =
                Vec3(scene.max.x() + gap - own.min.x(), scene.min.y() - own.min.y(), scene.center().z() - own.center().z());
        }
        doc.sealHistory();
        doc.perform(std::make_unique<InsertInstanceCommand>(at, std::move(instance)));
        doc.sealHistory();
        doc.selection().setInstance(at);
    }

    void duplicate(ToolContext& ctx, int i) {
        Instance copy = ctx.document.instance(i);
        copy.name = uniqueName(ctx, copy.name);
        // Beside the original, one width along +X, so the copy is seen at once.
        const Bounds b = restBounds(copy);
        copy.placement.position.x() += 1.25f * (b.max.x() - b.min.x());
        addInstance(ctx, std::move(copy), i + 1, false);
    }

    void remove(ToolContext& ctx, int i) {
        ctx.document.sealHistory();
        ctx.document.perform(std::make_unique<RemoveInstanceCommand>(i));
        ctx.document.sealHistory();
    }

    std::string uniqueName(const ToolContext& ctx, const std::string& base) const {
        auto taken = [&](const std::string& n) {
            for (const Instance& i : ctx.document.scene().instances)
                if (i.name == n) return true;
            return false;
        };
        for (int k = 2;; ++k) {
            const std::string candidate = base + " " + std::to_string(k);
            if (!taken(candidate)) return candidate;
        }
    }

    // A model to add: the same model as an instance already in the scene is that
    // instance's character (one load, one pointer); anything else through the cache.
    CharacterPtr characterFor(const ToolContext& ctx, const AssetSpec& spec) {
        const std::string key = AssetCache::keyOf(spec);
        for (const Instance& i : ctx.document.scene().instances)
            if (!i.source.model.empty() && AssetCache::keyOf(AssetSpec::fromArgument(i.source.model)) == key)
                return i.characterPtr();
        return cache_.character(spec);
    }

    // ---- files -------------------------------------------------------------------------

    void openDialog(FileDialogPurpose purpose, const std::string& path) {
        dialog_.open(purpose, path);
        dialogShown_ = true;
    }

    void onFileChosen(ToolContext& ctx, const std::string& path) {
        std::optional<std::string> error;
        switch (dialog_.purpose()) {
            case FileDialogPurpose::OpenScene: error = openScene(ctx, path); break;
            case FileDialogPurpose::SaveScene: error = saveScene(ctx, path); break;
            case FileDialogPurpose::AddModel: error = addModel(ctx, path); break;
            default: break;
        }
        if (error) {
            dialog_.showError(*error);
            ctx.status.error(*error);
            return;
        }
        dialog_.close();
    }

    std::optional<std::string> openScene(ToolContext& ctx, const std::string& path) {
        Scene scene;
        try {
            AssetCache fresh;  // what the file names, read again: it may have changed on disk
            scene = loadScene(path, fresh);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        Document& doc = ctx.document;
        doc.sealHistory();
        doc.perform(std::make_unique<ReplaceSceneCommand>("Open " + std::filesystem::path(path).filename().string(),
                                                          Document::sceneState(std::move(scene), path)));
        doc.sealHistory();
        scenePath_ = path;
        reveal = true;
        ctx.view.methodOverride = nullptr;  // each instance's own method, as the file says
        ctx.view.showFloor = doc.scene().settings.floor;
        ctx.frameScene();
        render::applySceneCamera(doc.scene().settings.camera, ctx.camera);
        ctx.status.info("opened scene " + path + " (" + std::to_string(doc.instanceCount()) + " instances)");
        return std::nullopt;
    }

    std::optional<std::string> saveScene(ToolContext& ctx, const std::string& path) {
        if (lowerExtension(path) != ".scene") return path + ": give a .scene name";
        // The view's floor switch and camera go into the file as the user sees them.
        Scene scene = ctx.document.scene();
        scene.settings.floor = ctx.view.showFloor;
        scene.settings.camera = render::sceneCameraOf(ctx.camera);
        try {
            marionette::saveScene(path, scene);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        ctx.document.markSaved();
        scenePath_ = path;
        ctx.status.info("saved scene " + path);
        return std::nullopt;
    }

    std::optional<std::string> addModel(ToolContext& ctx, const std::string& model) {
        const AssetSpec spec = AssetSpec::fromArgument(model);
        CharacterPtr character;
        try {
            character = characterFor(ctx, spec);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        Instance instance(character);
        instance.name = uniqueNameIfTaken(ctx, instance.name);
        instance.source.model = model;
        addInstance(ctx, std::move(instance), ctx.document.instanceCount(), true);
        ctx.status.info("added " + model);
        return std::nullopt;
    }

    std::string uniqueNameIfTaken(const ToolContext& ctx, const std::string& name) const {
        for (const Instance& i : ctx.document.scene().instances)
            if (i.name == name) return uniqueName(ctx, name);
        return name;
    }

    // ---- the panel ---------------------------------------------------------------------

    void drawOutliner(ToolContext& ctx) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        const float rowHeight = ImGui::GetFrameHeightWithSpacing();
        const float height = std::min(float(std::max(doc.instanceCount(), 1)) * rowHeight + 8.0f, 8.0f * rowHeight);
        ImGui::BeginChild("instances", ImVec2(0, height), true);
        std::optional<int> toggle, choose;
        for (int i = 0; i < doc.instanceCount(); ++i) {
            const Instance& instance = doc.instance(i);
            ImGui::PushID(i);
            bool visible = instance.visible;
            if (ImGui::Checkbox("##visible", &visible)) toggle = i;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("show or hide");
            ctx.probe.item("visible:" + instance.name);
            ImGui::SameLine();
            const std::string label = instance.name + (instance.visible ? "" : " (hidden)");
            if (ImGui::Selectable(label.c_str(), i == active)) choose = i;
            ctx.probe.item("instance:" + instance.name);
            ImGui::PopID();
        }
        ImGui::EndChild();
        if (choose) doc.selection().setInstance(*choose);
        if (toggle) {
            InstanceProperties p = InstanceProperties::of(doc.instance(*toggle));
            p.visible = !p.visible;
            editInstance(ctx, *toggle, p, (p.visible ? "Show " : "Hide ") + p.name);
        }
        if (ImGui::Button("Add model...")) openDialog(FileDialogPurpose::AddModel, "");
        ctx.probe.item("button:add-model");
        ImGui::SameLine();
        ImGui::BeginDisabled(active < 0);
        if (ImGui::Button("Duplicate")) duplicate(ctx, active);
        ctx.probe.item("button:duplicate");
        ImGui::SameLine();
        if (ImGui::Button("Delete")) remove(ctx, active);
        ctx.probe.item("button:delete");
        ImGui::EndDisabled();
    }

    void drawInstance(ToolContext& ctx, int i) {
        Document& doc = ctx.document;
        InstanceProperties p = InstanceProperties::of(doc.instance(i));

        // A rename is one edit, made when the field is left (or Enter pressed); until then
        // the field holds what is typed, and otherwise the instance's name.
        if (!nameActive_ || editedNameOf_ != i) {
            nameEdit_ = p.name;
            editedNameOf_ = i;
        }
        ImGui::SetNextItemWidth(-60);
        ImGui::InputText("Name", &nameEdit_);
        nameActive_ = ImGui::IsItemActive();
        ctx.probe.item("field:name");
        if (ImGui::IsItemDeactivatedAfterEdit() && !nameEdit_.empty() && nameEdit_ != p.name) {
            const std::string old = p.name;
            p.name = nameEdit_;
            editInstance(ctx, i, p, "Rename " + old + " to " + p.name);
        }

        // Number fields: a drag (or a typed value) is one edit, however many frames it lasts.
        auto field = [&](const char* label, Vec3& value, float speed, float lo, float hi, const char* format) {
            ImGui::SetNextItemWidth(-60);
            const bool changed = ImGui::DragFloat3(label, value.data(), speed, lo, hi, format);
            if (ImGui::IsItemActivated()) {
                doc.sealHistory();
                gesture_ = doc.newGesture();
            }
            ctx.probe.item(std::string("field:") + label);
            const bool done = ImGui::IsItemDeactivated();
            if (done) doc.sealHistory();
            return changed;
        };
        const float unit = std::max(sceneRestBounds(doc.scene()).radius(), 1e-3f) * 0.005f;
        Placement& q = p.placement;
        if (field("Position", q.position, unit, 0, 0, "%.3f")) editInstance(ctx, i, p, "Move " + p.name, gesture_);
        if (field("Rotation", q.rotationDegrees, 0.5f, -360, 360, "%.1f deg")) editInstance(ctx, i, p, "Turn " + p.name, gesture_);
        if (field("Scale", q.scale, 0.005f, 0.01f, 100, "%.3f")) editInstance(ctx, i, p, "Scale " + p.name, gesture_);

        ImGui::SetNextItemWidth(-60);
        if (ImGui::BeginCombo("Method", p.method->label)) {
            for (const SkinningMethod* m : skinningMethods()) {
                if (ImGui::Selectable(m->label, m == p.method) && m != p.method) {
                    InstanceProperties after = p;
                    after.method = m;
                    editInstance(ctx, i, after, std::string(m->shortLabel) + " for " + p.name);
                }
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", m->summary);
            }
            ImGui::EndCombo();
        }
        if (ctx.view.methodOverride && ImGui::IsItemHovered())
            ImGui::SetTooltip("the view shows every instance with %s (Skinning menu)", ctx.view.methodOverride->label);
        drawColor(ctx, i);
        ImGui::Checkbox("Move gizmo in the view (drag an axis)", &gizmoWanted_);
    }

    // Its own color over the material's, or the material's.
    void drawColor(ToolContext& ctx, int i) {
        Document& doc = ctx.document;
        const std::optional<Vec3> color = doc.instance(i).color;
        bool own = color.has_value();
        if (ImGui::Checkbox("Own color", &own)) {
            doc.sealHistory();
            // A color of its own starts as a cool blue: told apart from the material at once.
            doc.perform(std::make_unique<InstanceColorCommand>(doc, i, own ? std::optional<Vec3>(Vec3(0.55f, 0.65f, 0.85f))
                                                                           : std::nullopt, 0));
            doc.sealHistory();
        }
        ctx.probe.item("check:own-color");
        if (!own) return;
        ImGui::SameLine();
        Vec3 c = *color;
        // The picker is a popup of its own widgets: a change while the mouse is held down,
        // from press to release, is one edit.
        if (ImGui::ColorEdit3("##color", c.data(), ImGuiColorEditFlags_NoInputs)) {
            if (!colorGesture_) {
                doc.sealHistory();
                colorGesture_ = doc.newGesture();
            }
            doc.perform(std::make_unique<InstanceColorCommand>(doc, i, c.cwiseMax(0.0f).cwiseMin(1.0f), colorGesture_));
        }
        if (colorGesture_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            colorGesture_ = 0;
            doc.sealHistory();
        }
    }

    void drawLight(ToolContext& ctx) {
        Document& doc = ctx.document;
        SceneSettings s = doc.scene().settings;
        bool shadows = s.shadows, reflection = s.reflection;
        if (ImGui::Checkbox("Shadows (h)", &shadows)) onKey(ctx, ToggleShadows);
        ctx.probe.item("check:shadows");
        ImGui::SameLine();
        if (ImGui::Checkbox("Reflection (m)", &reflection)) onKey(ctx, ToggleReflection);
        ctx.probe.item("check:reflection");
        LightAngles a = lightAngles_ && lightFor_ == s.lightDirection ? *lightAngles_ : anglesOf(s.lightDirection);
        bool changed = false;
        ImGui::SetNextItemWidth(-110);
        changed |= lightSlider(ctx, "Light from", &a.azimuth, -180, 180);
        ImGui::SetNextItemWidth(-110);
        changed |= lightSlider(ctx, "Light height", &a.elevation, 2, 90);
        if (changed) {
            s.lightDirection = directionOf(a);
            lightAngles_ = a;  // keep the azimuth as set, even straight overhead
            lightFor_ = s.lightDirection;
            editSettings(ctx, s, "Turn the light", gesture_);
        }
        ImGui::TextDisabled("alt+drag in the view turns the light");
    }

    bool lightSlider(ToolContext& ctx, const char* label, float* value, float lo, float hi) {
        const bool changed = ImGui::SliderFloat(label, value, lo, hi, "%.0f deg");
        if (ImGui::IsItemActivated()) {
            ctx.document.sealHistory();
            gesture_ = ctx.document.newGesture();
        }
        ctx.probe.item(std::string("slider:") + label);
        if (ImGui::IsItemDeactivated()) ctx.document.sealHistory();
        return changed;
    }

    // ---- the light by alt+drag, and the move gizmo --------------------------------------

    bool dragLight(ToolContext& ctx, const InputEvent& e) {
        if (e.kind == InputEvent::Button && !e.pressed && e.code == GLFW_MOUSE_BUTTON_LEFT) {
            lightDrag_.reset();
            ctx.document.sealHistory();
            return true;
        }
        if (e.kind != InputEvent::Move) return true;
        LightAngles a = lightDrag_->start;
        a.azimuth = std::remainder(a.azimuth - 0.5f * float(e.x - lightDrag_->x0), 360.0f);
        a.elevation = std::clamp(a.elevation - 0.5f * float(e.y - lightDrag_->y0), 2.0f, 90.0f);
        SceneSettings s = ctx.document.scene().settings;
        s.lightDirection = directionOf(a);
        editSettings(ctx, s, "Turn the light", lightDrag_->gesture);
        return true;
    }

    bool gizmoShown(const ToolContext& ctx) const {
        // A scene of one character is posed, not arranged: no gizmo over it to catch a drag;
        // nor over a hidden instance, which would be dragged unseen.
        const Document& doc = ctx.document;
        return gizmoWanted_ && open && !ctx.panes.empty() && doc.instanceCount() > 1 && doc.activeInstance() >= 0 &&
               doc.instance(doc.activeInstance()).visible;
    }

    // At the active instance's feet (the bottom center of its rest bounds), 70 window units long.
    Gizmo gizmo(const ToolContext& ctx, const PaneView& pane) const {
        const Bounds b = restBounds(ctx.document.instance(ctx.document.activeInstance()));
        const Vec3 origin(b.center().x(), b.min.y(), b.center().z());
        return {origin, 70.0f * pane.worldPerScreenUnit(origin)};
    }

    bool startAxisDrag(ToolContext& ctx, const PaneView& pane, const InputEvent& e) {
        if (&pane != &ctx.panes.front()) return false;
        const Gizmo g = gizmo(ctx, pane);
        const Vec2 cursor(float(e.x), float(e.y));
        const auto o = pane.toScreen(g.origin);
        if (!o) return false;
        int best = -1;
        float nearest = 6.0f;  // window units: how close to an axis a press must be
        for (int axis = 0; axis < 3; ++axis) {
            const auto tip = pane.toScreen(g.origin + g.length * Vec3::Unit(axis));
            if (!tip) continue;
            const float d = distanceToSegment(cursor, *o, *tip);
            if (d < nearest) nearest = d, best = axis;
        }
        if (best < 0) return false;
        const auto t = closestOnAxis(pane.rayThrough(cursor.x(), cursor.y()), g.origin, Vec3::Unit(best));
        if (!t) return false;
        const int i = ctx.document.activeInstance();
        ctx.document.sealHistory();
        axisDrag_ = AxisDrag{ctx.document.newGesture(), i, best, g.origin, *t, ctx.document.instance(i).placement};
        return true;
    }

    bool dragAxis(ToolContext& ctx, const InputEvent& e) {
        if (e.kind == InputEvent::Button && !e.pressed && e.code == GLFW_MOUSE_BUTTON_LEFT) {
            axisDrag_.reset();
            ctx.document.sealHistory();
            return true;
        }
        if (e.kind != InputEvent::Move) return true;
        const AxisDrag& d = *axisDrag_;
        if (d.instance >= ctx.document.instanceCount() || ctx.panes.empty()) return true;
        const PaneView& pane = ctx.panes.front();
        const auto t = closestOnAxis(pane.rayThrough(float(e.x), float(e.y)), d.origin, Vec3::Unit(d.axis));
        if (!t) return true;
        InstanceProperties p = InstanceProperties::of(ctx.document.instance(d.instance));
        p.placement = d.placement;
        p.placement.position[d.axis] += *t - d.start;
        editInstance(ctx, d.instance, p, "Move " + p.name, d.gesture);
        return true;
    }

    void reportState(ToolContext& ctx) const {
        const Document& doc = ctx.document;
        const SceneSettings& s = doc.scene().settings;
        ctx.probe.state("instances", std::to_string(doc.instanceCount()));
        const int active = doc.activeInstance();
        ctx.probe.state("active", active >= 0 ? doc.instance(active).name : "-");
        std::string names;
        for (const Instance& i : doc.scene().instances) names += (names.empty() ? "" : ",") + i.name + (i.visible ? "" : "(hidden)");
        ctx.probe.state("outliner", names.empty() ? "-" : names);
        if (active >= 0) {
            const Vec3& p = doc.instance(active).placement.position;
            char text[96];
            std::snprintf(text, sizeof text, "%.3f %.3f %.3f", p.x(), p.y(), p.z());
            ctx.probe.state("position", text);
        }
        ctx.probe.state("shadows", s.shadows ? "on" : "off");
        ctx.probe.state("reflection", s.reflection ? "on" : "off");
        const LightAngles a = anglesOf(s.lightDirection);
        char light[48];
        std::snprintf(light, sizeof light, "%.0f %.0f", a.azimuth, a.elevation);
        ctx.probe.state("light", light);
        ctx.probe.state("scene", scenePath_.empty() ? "-" : scenePath_);
        ctx.probe.state("scene-dialog", dialog_.isOpen() ? "open" : "none");
    }

    FileDialog dialog_;
    bool dialogShown_ = false;
    std::uint64_t seenRevision_ = 0;
    AssetCache cache_;          // models added from the panel, loaded once each
    std::string scenePath_;     // the last scene opened or saved
    std::string nameEdit_;      // the name field while it is edited
    int editedNameOf_ = -1;
    bool nameActive_ = false;
    std::uint64_t gesture_ = 0;
    std::uint64_t colorGesture_ = 0;  // while the color picker is dragged
    bool gizmoWanted_ = true;
    std::optional<LightAngles> lightAngles_;  // as the sliders last set them
    Vec3 lightFor_ = Vec3::Zero();            // ... for this direction
    std::optional<LightDrag> lightDrag_;
    std::optional<AxisDrag> axisDrag_;
};

}  // namespace

std::unique_ptr<Tool> makeSceneTool() { return std::make_unique<SceneTool>(); }

}  // namespace marionette::app
