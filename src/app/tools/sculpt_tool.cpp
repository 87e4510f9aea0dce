// Sculpt (docs/deformers.md, "In the viewer"): make pose-space deformation examples by hand.
// Pose the character, turn the tool on (b), and brush the posed mesh: grab drags the
// vertices under the brush in the view plane, smooth relaxes them toward their neighbors'
// mean (sculpt_brush.hpp). "Add as corrective" makes the sculpted mesh an example of the
// instance's correctives (core/psd: the pose and its target, pulled back through the base
// method by the PoseSpaceDeformer itself), so that pose gets the shape and poses near it a
// blend of it; "Save correctives" writes them as a .psd file with its poses and meshes.
//
// The sculpt in progress is the tool's, like mesh IK's handles, but each stroke is an edit
// (one per drag, merged frame by frame) and so is the add: ctrl+z takes back either. It is
// shown as what adding it would give (the instance's correctives plus this example, which
// reproduces it exactly in its pose), drawn in place of the document's scene; it belongs to
// its pose, and waits while the pose is another (undo the pose change, add it, or discard it).
// The rest pose takes no correction, so there is nothing to sculpt there.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "app/tools/sculpt_brush.hpp"
#include "app/tools/tool.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/obj/obj_writer.hpp"
#include "core/io/pose_file.hpp"
#include "core/psd/pose_space_deformer.hpp"
#include "core/psd/psd_file.hpp"

namespace marionette::app {

namespace {

enum Action { Toggle };
const KeyBinding kKeys[] = {
    {GLFW_KEY_B, 0, Toggle, "b", "sculpt: grab and smooth brushes for pose-space correctives (on/off)"},
};

enum class Brush { Grab, Smooth };

// A sculpted posed mesh: the target of an example not yet added.
struct Sculpt {
    int instance = -1;
    CharacterPtr character;
    Pose pose;
    std::vector<Vec3> target;  // character space, rest mesh order
};

// The sculpt in progress, shared by the tool and the edits that change it.
struct SculptState {
    std::optional<Sculpt> sculpt;
    std::uint64_t revision = 1;  // every change, so the preview knows when to rebuild
    void set(const std::optional<Sculpt>& s) {
        sculpt = s;
        ++revision;
    }
};
using SculptStatePtr = std::shared_ptr<SculptState>;

// One stroke (or a discard): the sculpt before and after.
class SculptEdit final : public Command {
public:
    SculptEdit(std::string label, SculptStatePtr state, std::optional<Sculpt> before, std::optional<Sculpt> after,
               std::uint64_t gesture)
        : label_(std::move(label)), state_(std::move(state)), before_(std::move(before)), after_(std::move(after)),
          gesture_(gesture) {}
    std::string label() const override { return label_; }
    void apply(Document&) override { state_->set(after_); }
    void revert(Document&) override { state_->set(before_); }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SculptEdit*>(&next);
        if (!n || gesture_ == 0 || n->gesture_ != gesture_) return false;
        after_ = n->after_;
        return true;
    }
    bool changesNothing() const override {
        return before_.has_value() == after_.has_value() && (!before_ || before_->target == after_->target);
    }
    std::size_t bytes() const override {
        return sizeof(*this) + ((before_ ? before_->target.size() : 0) + (after_ ? after_->target.size() : 0)) * sizeof(Vec3);
    }

private:
    std::string label_;
    SculptStatePtr state_;
    std::optional<Sculpt> before_, after_;
    std::uint64_t gesture_;
};

// "Add as corrective": the instance's correctives replaced by ones with the sculpt as an
// example, and the sculpt consumed.
class AddCorrectiveEdit final : public Command {
public:
    AddCorrectiveEdit(SculptStatePtr state, Sculpt sculpt, PoseSpaceDeformerPtr before, PoseSpaceDeformerPtr after)
        : state_(std::move(state)), sculpt_(std::move(sculpt)), before_(std::move(before)), after_(std::move(after)) {}
    std::string label() const override { return "Add corrective"; }
    void apply(Document& document) override {
        document.instanceForEdit(sculpt_.instance).setCorrectives(after_);
        state_->set(std::nullopt);
    }
    void revert(Document& document) override {
        document.instanceForEdit(sculpt_.instance).setCorrectives(before_);
        state_->set(sculpt_);
    }
    std::size_t bytes() const override { return sizeof(*this) + 2 * sculpt_.target.size() * sizeof(Vec3); }

private:
    SculptStatePtr state_;
    Sculpt sculpt_;
    PoseSpaceDeformerPtr before_, after_;
};

// The instance's correctives with `sculpt` as one more example (replacing one at the same
// pose: sculpting over an example edits it). Throws InputError as the deformer does.
PoseSpaceDeformerPtr withExample(const Instance& instance, const Sculpt& sculpt) {
    std::vector<PsdExample> examples;
    if (instance.correctives())
        for (const PsdExample& e : instance.correctives()->examples())
            if (!e.pose.nearlyEquals(sculpt.pose, 1e-6f)) examples.push_back(e);
    examples.push_back({sculpt.pose, sculpt.target, "sculpted example " + std::to_string(examples.size() + 1), 0});
    // The pose-space joints are chosen again from the examples: a new example may bend a
    // joint the others leave alone.
    return std::make_shared<PoseSpaceDeformer>(instance.characterPtr(), std::move(examples));
}

class SculptTool final : public Tool {
public:
    const char* name() const override { return "Sculpt"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }
    void onKey(ToolContext&, int action) override {
        if (action != Toggle) return;
        on_ = !on_;
        if (on_) reveal = true;
    }
    void drawMenu(ToolContext&, Menu menu) override {
        if (menu == Menu::Tools) ImGui::MenuItem("Sculpt correctives", "b", &on_);
    }

    void update(ToolContext& ctx) override {
        refreshPreview(ctx);
        report(ctx);
    }

    void layoutPanes(ToolContext& ctx, std::vector<PaneSpec>& panes) override {
        refreshPreview(ctx);
        if (!previewShown_) return;
        for (PaneSpec& p : panes)
            if (p.scene == &ctx.document.scene()) p.scene = &preview_;
    }

    bool onInput(ToolContext& ctx, const InputEvent& e) override {
        if (!on_) return false;
        if (e.kind == InputEvent::Button && e.code == GLFW_MOUSE_BUTTON_LEFT) {
            if (e.pressed) return press(ctx, e);
            if (!stroking_) return false;
            stroking_ = false;
            ctx.document.sealHistory();
            return true;
        }
        if (e.kind == InputEvent::Move && stroking_) {
            stroke(ctx, e.x, e.y);
            return true;
        }
        if (e.kind == InputEvent::Key && stroking_) return true;  // no undo in the middle of a stroke
        return false;
    }

    void drawOverlay(ToolContext&, const Overlay& overlay) override {
        if (!on_) return;
        const ImVec2 mouse = ImGui::GetIO().MousePos;
        if (!overlay.pane().rect().contains(mouse.x, mouse.y)) return;
        const ImU32 color = brush_ == Brush::Grab ? IM_COL32(255, 170, 40, 230) : IM_COL32(110, 200, 255, 230);
        overlay.drawList()->AddCircle(mouse, radius_, color, 48, stroking_ ? 2.5f : 1.5f);
        overlay.drawList()->AddCircle(mouse, radius_ * std::sqrt(1.0f - std::sqrt(0.5f)), color & 0x80FFFFFF, 32, 1.0f);
    }

    void drawPanel(ToolContext& ctx) override {
        const int active = ctx.document.activeInstance();
        ImGui::Checkbox("Sculpt with the mouse (b)", &on_);
        ctx.probe.item("sculpt:enable");
        if (ImGui::RadioButton("Grab", brush_ == Brush::Grab)) brush_ = Brush::Grab;
        ctx.probe.item("sculpt:grab");
        ImGui::SameLine();
        if (ImGui::RadioButton("Smooth", brush_ == Brush::Smooth)) brush_ = Brush::Smooth;
        ctx.probe.item("sculpt:smooth");
        ImGui::SliderFloat("radius", &radius_, 5.0f, 200.0f, "%.0f px");
        ImGui::SliderFloat("strength", &strength_, 0.05f, 1.0f, "%.2f");
        ImGui::TextDisabled("(the inner ring: where the brush gives half)");

        const Instance* instance = active >= 0 ? &ctx.document.instance(active) : nullptr;
        const auto& psd = instance ? instance->correctives() : nullptr;
        const int examples = psd ? int(psd->examples().size()) : 0;
        ImGui::Text("correctives: %d example%s", examples, examples == 1 ? "" : "s");
        const Sculpt* s = state_->sculpt ? &*state_->sculpt : nullptr;
        const bool here = s && instance && sculptFits(*s, *instance);
        if (!s) ImGui::TextDisabled(instance && atRest(*instance) ? "pose the character to sculpt" : "no sculpt yet");
        else if (here) ImGui::Text("sculpt: %d vertices moved", movedCount_);
        else ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "the sculpt waits at another pose");

        ImGui::BeginDisabled(!here);
        if (ImGui::Button("Add as corrective")) add(ctx);
        ctx.probe.item("sculpt:add");
        ImGui::EndDisabled();
        ImGui::SameLine();
        ImGui::BeginDisabled(!s);
        if (ImGui::Button("Discard sculpt"))
            ctx.document.perform(std::make_unique<SculptEdit>("Discard sculpt", state_, state_->sculpt, std::nullopt, 0));
        ctx.probe.item("sculpt:discard");
        ImGui::EndDisabled();

        ImGui::SetNextItemWidth(-90);
        ImGui::InputTextWithHint("##psd", "correctives.psd", &savePath_);
        ctx.probe.item("sculpt:save-path");
        ImGui::SameLine();
        ImGui::BeginDisabled(!psd || savePath_.empty());
        if (ImGui::Button("Save...")) save(ctx, *instance);
        ctx.probe.item("sculpt:save");
        ImGui::EndDisabled();
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("Writes the .psd file and, beside it, each example's pose and OBJ mesh");
    }

private:
    // For window tests: the state, and where the active mesh is on screen (to aim a stroke).
    void report(ToolContext& ctx) const {
        if (!ctx.probe.enabled()) return;
        const int active = ctx.document.activeInstance();
        const Instance* instance = active >= 0 ? &ctx.document.instance(active) : nullptr;
        const auto& psd = instance ? instance->correctives() : nullptr;
        ctx.probe.state("sculpt", on_ ? "on" : "off");
        ctx.probe.state("sculpt:brush", brush_ == Brush::Grab ? "grab" : "smooth");
        ctx.probe.state("sculpt:examples", std::to_string(psd ? psd->examples().size() : 0));
        ctx.probe.state("sculpt:pending", !state_->sculpt ? "none" : previewShown_ ? "here" : "elsewhere");
        ctx.probe.state("sculpt:moved", std::to_string(movedCount_));
        if (!instance || ctx.panes.empty()) return;
        float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
        const Affine world = instance->worldMatrix();
        for (const Vec3& p : instance->positions(ctx.panes.front().methodFor(*instance)))
            if (const auto q = ctx.panes.front().toScreen(world * p)) {
                x0 = std::min(x0, q->x()), y0 = std::min(y0, q->y());
                x1 = std::max(x1, q->x()), y1 = std::max(y1, q->y());
            }
        char text[96];
        std::snprintf(text, sizeof text, "%d %d %d %d", int(x0), int(y0), int(x1), int(y1));
        ctx.probe.state("sculpt:bounds", text);
    }

    static bool atRest(const Instance& instance) {
        return instance.pose().nearlyEquals(Pose::rest(instance.character().skeleton), 1e-6f);
    }
    static bool sculptFits(const Sculpt& s, const Instance& instance) {
        return s.character == instance.characterPtr() && s.pose.nearlyEquals(instance.pose(), 0.0f);
    }

    // The preview: the document's scene with the active instance's correctives extended by
    // the sculpt, rebuilt when either changes.
    void refreshPreview(ToolContext& ctx) {
        const Document& doc = ctx.document;
        std::uint64_t key = doc.sceneRevision() * 1000003u + state_->revision;
        for (const Instance& i : doc.scene().instances) key = key * 31u + i.poseRevision();
        if (key == previewKey_) return;
        previewKey_ = key;
        previewShown_ = false;
        movedCount_ = 0;
        const Sculpt* s = state_->sculpt ? &*state_->sculpt : nullptr;
        if (!s || s->instance >= doc.instanceCount() || !sculptFits(*s, doc.instance(s->instance))) return;
        const Instance& instance = doc.instance(s->instance);
        try {
            preview_ = doc.scene();
            preview_.instances[s->instance].setCorrectives(withExample(instance, *s));
            previewShown_ = true;
            const std::vector<Vec3>& before = instance.positions();
            for (std::size_t v = 0; v < before.size(); ++v) movedCount_ += (before[v] - s->target[v]).norm() > 0;
        } catch (const std::exception& e) {
            ctx.status.error(std::string("sculpt: ") + e.what());
        }
    }

    // What the brush works on in `instance`: the sculpt at its pose, or the mesh as shown.
    std::vector<Vec3> current(const Instance& instance, const PaneView& pane) const {
        if (state_->sculpt && sculptFits(*state_->sculpt, instance)) return state_->sculpt->target;
        return instance.positions(pane.methodFor(instance));
    }

    bool press(ToolContext& ctx, const InputEvent& e) {
        const PaneView* pane = ctx.paneAt(e.x, e.y);
        const int active = ctx.document.activeInstance();
        if (!pane || active < 0) return false;
        const Instance& instance = ctx.document.instance(active);
        if (!instance.character().hasMesh()) return false;
        const std::vector<Vec3> mesh = current(instance, *pane);
        world_ = instance.worldMatrix();
        toCharacter_ = world_.linear().inverse();
        worldMesh_.resize(mesh.size());
        for (std::size_t v = 0; v < mesh.size(); ++v) worldMesh_[v] = world_ * mesh[v];
        const Ray ray = pane->rayThrough(float(e.x), float(e.y));
        const auto t = rayHitMesh(ray.origin, ray.direction, worldMesh_, instance.character().mesh.triangles);
        if (!t) return false;  // off the mesh: the camera orbits as usual
        if (atRest(instance)) {
            ctx.status.error("sculpt: the rest pose takes no correction; pose the character first");
            return true;
        }
        if (state_->sculpt && !sculptFits(*state_->sculpt, instance)) {
            ctx.status.error("sculpt: a sculpt waits at another pose; add it there or discard it first");
            return true;
        }
        if (!neighbors_ || neighborsOf_ != instance.characterPtr()) {
            neighbors_.emplace(instance.character().mesh);
            neighborsOf_ = instance.characterPtr();
        }
        stroking_ = true;
        paneIndex_ = int(pane - ctx.panes.data());
        instance_ = active;
        center_ = ray.at(*t);
        normal_ = (center_ - pane->eye()).normalized();
        worldRadius_ = radius_ * pane->worldPerScreenUnit(center_);
        start_ = mesh;
        footprint_ = brushFootprint(worldMesh_, center_, worldRadius_);
        ctx.document.sealHistory();
        gesture_ = ctx.document.newGesture();
        if (brush_ == Brush::Smooth) stroke(ctx, e.x, e.y);
        ctx.probe.state("sculpt:footprint", std::to_string(footprint_.vertices.size()));
        return true;
    }

    void stroke(ToolContext& ctx, double x, double y) {
        if (paneIndex_ >= int(ctx.panes.size()) || instance_ >= ctx.document.instanceCount()) return;
        const PaneView& pane = ctx.panes[paneIndex_];
        const Instance& instance = ctx.document.instance(instance_);
        const Ray ray = pane.rayThrough(float(x), float(y));
        Sculpt after{instance_, instance.characterPtr(), instance.pose(), {}};
        if (brush_ == Brush::Grab) {
            // The cursor on the view plane through the point first grabbed.
            const float along = ray.direction.dot(normal_);
            if (std::abs(along) < 1e-6f) return;
            const Vec3 p = ray.at((center_ - ray.origin).dot(normal_) / along);
            after.target = start_;
            grab(footprint_, start_, toCharacter_ * (p - center_), strength_, after.target);
        } else {
            // Smooth where the brush is now, on the mesh as the stroke has left it.
            after.target = current(instance, pane);
            for (std::size_t v = 0; v < after.target.size(); ++v) worldMesh_[v] = world_ * after.target[v];
            const auto t = rayHitMesh(ray.origin, ray.direction, worldMesh_, instance.character().mesh.triangles);
            if (!t) return;
            const Vec3 at = ray.at(*t);
            // In character space, where the mesh is: the footprint's radius scaled with the placement.
            const BrushFootprint f = brushFootprint(worldMesh_, at, radius_ * pane.worldPerScreenUnit(at));
            smooth(f, *neighbors_, strength_, after.target);
        }
        ctx.document.perform(std::make_unique<SculptEdit>(brush_ == Brush::Grab ? "Sculpt: grab" : "Sculpt: smooth",
                                                          state_, state_->sculpt, std::move(after), gesture_));
    }

    void add(ToolContext& ctx) {
        const Sculpt& s = *state_->sculpt;
        const Instance& instance = ctx.document.instance(s.instance);
        try {
            PoseSpaceDeformerPtr after = withExample(instance, s);
            ctx.document.sealHistory();
            ctx.document.perform(std::make_unique<AddCorrectiveEdit>(state_, s, instance.correctives(), after));
            ctx.status.info("added the sculpt as corrective example " + std::to_string(after->examples().size()));
        } catch (const std::exception& e) {
            ctx.status.error(std::string("sculpt: ") + e.what());
        }
    }

    // The .psd file and, beside it, NAME-1.pose, NAME-1.obj, ... (paths in it relative to
    // it), each written atomically, the .psd last: a failure leaves no .psd naming missing files.
    void save(ToolContext& ctx, const Instance& instance) {
        namespace fs = std::filesystem;
        try {
            const PoseSpaceDeformer& psd = *instance.correctives();
            const fs::path path(savePath_);
            const fs::path folder = path.parent_path();
            const std::string stem = path.stem().string();
            PsdFile file;
            const Character& c = instance.character();
            for (std::size_t i = 0; i < psd.examples().size(); ++i) {
                const PsdExample& e = psd.examples()[i];
                const std::string name = stem + "-" + std::to_string(i + 1);
                writePose((folder / (name + ".pose")).string(), e.pose, c.skeleton);
                writeObj((folder / (name + ".obj")).string(), e.target, c.mesh.triangles,
                         "pose-space example " + std::to_string(i + 1) + " of " + c.name);
                file.examples.push_back({name + ".pose", name + ".obj", 0});
            }
            // The joints spanning pose space, by name: the file gives back the same deformer.
            for (int j : psd.joints()) file.joints.push_back(c.skeleton.joint(j).name);
            writeFileAtomically(path.string(), formatPsd(file));
            ctx.status.info("saved " + std::to_string(psd.examples().size()) + " correctives to " + savePath_);
        } catch (const std::exception& e) {
            ctx.status.error(std::string("sculpt: ") + e.what());
        }
    }

    SculptStatePtr state_ = std::make_shared<SculptState>();
    bool on_ = false;
    Brush brush_ = Brush::Grab;
    float radius_ = 40.0f, strength_ = 1.0f;
    std::string savePath_;

    Scene preview_;
    bool previewShown_ = false;
    std::uint64_t previewKey_ = 0;
    int movedCount_ = 0;

    std::optional<VertexNeighbors> neighbors_;
    CharacterPtr neighborsOf_;

    // The stroke under way.
    bool stroking_ = false;
    int paneIndex_ = 0, instance_ = 0;
    Affine world_ = Affine::Identity();
    Mat3 toCharacter_ = Mat3::Identity();
    std::vector<Vec3> worldMesh_, start_;
    Vec3 center_ = Vec3::Zero(), normal_ = Vec3::UnitZ();
    float worldRadius_ = 0;
    BrushFootprint footprint_;
    std::uint64_t gesture_ = 0;
};

}  // namespace

std::unique_ptr<Tool> makeSculptTool() { return std::make_unique<SculptTool>(); }

}  // namespace marionette::app
