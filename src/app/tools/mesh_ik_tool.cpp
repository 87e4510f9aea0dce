// Mesh IK (docs/mesh-ik.md): pose the active instance's mesh by dragging its vertices, with
// the shapes it may take learned from examples (poses of the character, frames of its clip,
// OBJ files), and no skeleton in the solve.
//
// With the tool on (e, or the panel's checkbox), a click on the mesh makes the vertex under
// the cursor a handle (shift-click adds another), and a ctrl-drag of a box makes every seen
// vertex inside one handle (or freezes them, or unfreezes them: the panel's region mode).
// Dragging a handle moves it in the view plane and the mesh follows: one Gauss-Newton step a
// frame from the last weights, the sparse factor reused (core/meshik/meshik_session.hpp).
// The blending weights show live in the panel.
//
// Each drag is one edit (undo per drag): the instance's character is replaced by a copy
// whose rest mesh is the result, shown at its rest pose, merged frame by frame within the
// drag's gesture. "Back to the skinned mesh" is an edit too. Handles, the frozen set and the
// examples are the tool's own state, like a selection: they change no document content.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/tools/tool.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/obj/obj_writer.hpp"
#include "core/io/pose_file.hpp"
#include "core/meshik/example_sources.hpp"
#include "core/meshik/meshik_session.hpp"
#include "core/meshik/vertex_picking.hpp"

namespace marionette::app {

namespace {

enum Action { Toggle };

const KeyBinding kKeys[] = {
    {GLFW_KEY_E, 0, Toggle, "e", "mesh IK: click and drag vertices (on/off)"},
};

constexpr float kPickRadius = 10.0f;  // window units
enum class RegionMode { Handles, Freeze, Unfreeze };

// One drag of mesh IK, or the way back to the skinned mesh: the instance before and after.
// The "after" instance holds a character whose rest mesh is the result.
class MeshIkEdit final : public Command {
public:
    MeshIkEdit(std::string label, int instance, Instance before, Instance after, std::uint64_t gesture)
        : label_(std::move(label)), instance_(instance), before_(std::move(before)), after_(std::move(after)),
          gesture_(gesture) {}

    std::string label() const override { return label_; }
    void apply(Document& document) override { document.replaceInstance(instance_, after_); }
    void revert(Document& document) override { document.replaceInstance(instance_, before_); }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const MeshIkEdit*>(&next);
        if (!n || gesture_ == 0 || n->gesture_ != gesture_ || n->instance_ != instance_) return false;
        after_ = n->after_;
        return true;
    }
    bool changesNothing() const override {
        return before_.characterPtr() == after_.characterPtr() && before_.pose().nearlyEquals(after_.pose(), 0.0f);
    }
    std::size_t bytes() const override {
        // The result's character is held here alone (the one before is shared with the scene
        // or an earlier edit): its mesh and weights are what count.
        const Character& c = after_.character();
        return sizeof(*this) + c.mesh.positions.size() * sizeof(Vec3) + c.mesh.triangles.size() * sizeof(Triangle) +
               c.weights.vertexCount() * 6 * (sizeof(float) + sizeof(std::uint32_t));
    }

private:
    std::string label_;
    int instance_;
    Instance before_, after_;
    std::uint64_t gesture_;
};

// The instance `like` with `character` in its place, at the character's rest pose.
Instance instanceOf(CharacterPtr character, const Instance& like, const Pose* pose = nullptr) {
    Instance out(std::move(character), like.name);
    out.placement = like.placement;
    out.method = like.method;
    out.visible = like.visible;
    out.animation = like.animation;
    if (pose) out.setPose(*pose);
    return out;
}

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

class MeshIkTool final : public Tool {
public:
    const char* name() const override { return "Mesh IK"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }
    void onKey(ToolContext&, int action) override {
        if (action != Toggle) return;
        on_ = !on_;
        if (on_) reveal = true;
    }

    void drawMenu(ToolContext&, Menu menu) override {
        if (menu != Menu::Tools) return;
        ImGui::MenuItem("Mesh IK: drag vertices", "e", &on_);
    }

    void update(ToolContext& ctx) override {
        sync(ctx);
        if (dragging_ && pendingSolve_) {
            solve(ctx, 1);
            pendingSolve_ = false;
        }
        report(ctx);
    }

    bool onInput(ToolContext& ctx, const InputEvent& e) override {
        if (!on_ || !session_) return false;
        if (e.kind == InputEvent::Button && e.code == GLFW_MOUSE_BUTTON_LEFT) {
            if (e.pressed) return press(ctx, e);
            release(ctx);
            return true;
        }
        if (e.kind == InputEvent::Move && (dragging_ || boxing_)) {
            moveTo(ctx, e);
            return true;
        }
        // Keys wait for the release: an undo in the middle of a drag would take back the
        // drag's frames so far while the next frame makes them again.
        if (e.kind == InputEvent::Key && (dragging_ || boxing_)) return true;
        return false;
    }

    void drawOverlay(ToolContext& ctx, const Overlay& overlay) override {
        if (!on_ || !session_ || !showsSession(ctx)) return;
        const Instance& inst = ctx.document.instance(instance_);
        const Affine world = inst.worldMatrix();
        const std::vector<Vec3>& p = session_->mesh();
        // Frozen vertices as small blue dots (at most a few thousand of them drawn).
        if (session_->frozenCount() > 0) {
            const int step = std::max(1, session_->frozenCount() / 3000);
            int k = 0;
            for (int v = 0; v < session_->vertexCount(); ++v)
                if (session_->frozen(v) && k++ % step == 0) overlay.dot(world * p[v], 2.0f, IM_COL32(74, 144, 217, 255));
        }
        // Handles in red (the dragged one in orange): a one-vertex handle as a dot, a region's
        // vertices as small dots, so the mesh still shows through.
        for (int h = 0; h < int(session_->handles().size()); ++h) {
            const bool active = dragging_ && h == session_->draggedHandle();
            const float radius = session_->handles()[h].size() == 1 ? 5.0f : 1.8f;
            for (int v : session_->handles()[h])
                overlay.dot(world * p[v], radius, active ? IM_COL32(255, 170, 40, 255) : IM_COL32(224, 80, 60, 255));
        }
        if (boxing_ && &overlay.pane() == boxPane(ctx)) {
            const auto mode = regionMode_ == RegionMode::Handles  ? IM_COL32(224, 80, 60, 255)
                              : regionMode_ == RegionMode::Freeze ? IM_COL32(74, 144, 217, 255)
                                                                  : IM_COL32(200, 200, 200, 255);
            overlay.drawList()->AddRect(ImVec2(boxFrom_.x(), boxFrom_.y()), ImVec2(boxTo_.x(), boxTo_.y()), mode, 0.0f, 0, 1.5f);
        }
    }

    void drawPanel(ToolContext& ctx) override {
        if (!session_) {
            ImGui::TextDisabled("the active instance has no mesh");
            return;
        }
        ImGui::Checkbox("Drag vertices (e)", &on_);
        ctx.probe.item("meshik:enable");
        ImGui::SameLine();
        ImGui::TextDisabled("(?)");
        if (ImGui::IsItemHovered()) {
            ImGui::BeginTooltip();
            ImGui::TextUnformatted(
                "Click a vertex: it becomes the handle (shift-click: one more handle).\n"
                "Ctrl+drag a box: its seen vertices become one handle (shift: added),\n"
                "or are frozen, or unfrozen, as chosen below.\n"
                "Drag a handle: the mesh follows, the other handles and the frozen\n"
                "vertices stay. Each drag is one edit: ctrl+z undoes it.\n"
                "Examples teach the mesh how to bend; with none, it keeps its rest shape.");
            ImGui::EndTooltip();
        }
        drawRegion(ctx);
        drawExamples(ctx);
        drawResult(ctx);
    }

private:
    // ---- the session and the document --------------------------------------------------------

    // Follows the active instance: a new session for a new character (not for the ones our
    // drags made), and the mesh handed to the session when something else changed it (undo,
    // redo, the sliders).
    void sync(ToolContext& ctx) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0) {
            session_.reset();
            return;
        }
        const Instance& inst = doc.instance(active);
        const CharacterPtr& c = inst.characterPtr();
        if (!ours(c.get()) && c != base_) {
            base_ = c;
            session_.reset();
            derived_.clear();
            if (c->hasMesh()) session_ = std::make_unique<meshik::MeshIkSession>(c->mesh.positions, c->mesh.triangles);
            shown_ = nullptr;
            dragging_ = boxing_ = false;
        }
        instance_ = active;
        if (!session_ || dragging_) return;
        if (shown_ != c.get() || shownRevision_ != inst.poseRevision()) {
            session_->setMesh(inst.positions());
            shown_ = c.get();
            shownRevision_ = inst.poseRevision();
        }
    }

    // A character one of our drags made (of the current base).
    bool ours(const Character* c) const {
        return std::any_of(derived_.begin(), derived_.end(), [&](const auto& w) { return w.lock().get() == c; });
    }
    bool showsSession(const ToolContext& ctx) const {
        return instance_ >= 0 && instance_ < ctx.document.instanceCount() && session_ &&
               int(ctx.document.instance(instance_).character().mesh.positions.size()) == session_->vertexCount();
    }

    // The session's mesh into the document: the instance's character replaced by a copy whose
    // rest mesh is the result (one edit per gesture).
    void commit(ToolContext& ctx, const char* label, std::uint64_t gesture) {
        Document& doc = ctx.document;
        const Instance& inst = doc.instance(instance_);
        auto c = std::make_shared<Character>(*base_);  // the derived caches are not copied
        c->mesh.positions = session_->mesh();
        derived_.erase(std::remove_if(derived_.begin(), derived_.end(), [](const auto& w) { return w.expired(); }),
                       derived_.end());
        derived_.push_back(c);
        // The character shown until now stays alive to the end of the next frame: a tool
        // that looked at it in this frame's update may still read it in its panel.
        replaced_ = inst.characterPtr();
        doc.perform(std::make_unique<MeshIkEdit>(label, instance_, inst, instanceOf(c, inst), gesture));
        shown_ = c.get();
        shownRevision_ = doc.instance(instance_).poseRevision();
    }

    void backToSkinned(ToolContext& ctx) {
        Document& doc = ctx.document;
        const Instance& inst = doc.instance(instance_);
        doc.sealHistory();
        doc.perform(std::make_unique<MeshIkEdit>("Back to the skinned mesh", instance_, inst,
                                                 instanceOf(base_, inst, &basePose_), 0));
        doc.sealHistory();
    }

    // ---- input ----------------------------------------------------------------------------

    // The seen vertices of the active instance as `pane` shows them, in world space.
    meshik::VertexPicker picker(const ToolContext& ctx, const PaneView& pane) {
        const Instance& inst = ctx.document.instance(instance_);
        const Affine world = inst.worldMatrix();
        pickPositions_.resize(session_->mesh().size());
        std::vector<std::optional<Vec2>> screen(pickPositions_.size());
        for (std::size_t v = 0; v < pickPositions_.size(); ++v) {
            pickPositions_[v] = world * session_->mesh()[v];
            screen[v] = pane.toScreen(pickPositions_[v]);
        }
        return meshik::VertexPicker(pickPositions_, session_->triangles(), std::move(screen), pane.eye());
    }

    bool press(ToolContext& ctx, const InputEvent& e) {
        const PaneView* pane = ctx.paneAt(e.x, e.y);
        if (!pane || !showsSession(ctx)) return false;
        paneIndex_ = int(pane - ctx.panes.data());
        const Vec2 at(float(e.x), float(e.y));
        if (e.mods & GLFW_MOD_CONTROL) {
            boxing_ = true;
            boxAdds_ = (e.mods & GLFW_MOD_SHIFT) != 0;
            boxFrom_ = boxTo_ = at;
            return true;
        }
        const int v = picker(ctx, *pane).nearest(at, kPickRadius);
        if (v < 0) return false;  // not on the mesh: the camera's
        int handle = session_->handleOf(v);
        if (handle < 0) {
            if (!(e.mods & GLFW_MOD_SHIFT)) session_->clearHandles();
            handle = session_->addHandle({v});
        }
        // The drag moves the handle in the view plane through the grabbed vertex.
        const Affine world = ctx.document.instance(instance_).worldMatrix();
        grab_ = world * session_->mesh()[v];
        grabNormal_ = (pane->eye() - grab_).normalized();
        toCharacter_ = world.linear().inverse();
        if (session_->handles().empty()) return true;
        // "Back to the skinned mesh" returns to the pose the skeleton last had.
        if (ctx.document.instance(instance_).characterPtr() == base_) basePose_ = ctx.document.instance(instance_).pose();
        try {
            const auto start = std::chrono::steady_clock::now();
            session_->beginDrag(handle);
            prepareMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        } catch (const std::exception& ex) {
            ctx.status.error(std::string("mesh IK: ") + ex.what());
            return true;
        }
        dragging_ = true;
        moved_ = false;
        frozenBefore_ = session_->mesh();
        ctx.document.sealHistory();
        gesture_ = ctx.document.newGesture();
        return true;
    }

    void moveTo(ToolContext& ctx, const InputEvent& e) {
        if (boxing_) {
            boxTo_ = Vec2(float(e.x), float(e.y));
            return;
        }
        const PaneView* pane = paneIndex_ < int(ctx.panes.size()) ? &ctx.panes[paneIndex_] : nullptr;
        if (!pane) return;
        const Ray ray = pane->rayThrough(float(e.x), float(e.y));
        const float along = ray.direction.dot(grabNormal_);
        if (std::abs(along) < 1e-6f) return;
        const Vec3 p = ray.at((grab_ - ray.origin).dot(grabNormal_) / along);
        offset_ = toCharacter_ * (p - grab_);
        pendingSolve_ = moved_ = true;
    }

    void release(ToolContext& ctx) {
        if (boxing_) {
            boxing_ = false;
            const PaneView* pane = boxPane(ctx);
            if (!pane) return;
            const std::vector<int> inside = picker(ctx, *pane).inside(meshik::boxThrough(boxFrom_, boxTo_));
            switch (regionMode_) {
                case RegionMode::Handles:
                    if (!boxAdds_) session_->clearHandles();
                    session_->addHandle(inside);
                    break;
                case RegionMode::Freeze: session_->freeze(inside); break;
                case RegionMode::Unfreeze: session_->unfreeze(inside); break;
            }
            return;
        }
        if (!dragging_) return;
        if (moved_) {
            solve(ctx, 1);  // the last move, if a frame has not run it yet
            session_->endDrag(8);
            commit(ctx, "Mesh IK drag", gesture_);
            ++drags_;
            frozenMoved_ = 0.0f;
            for (int v = 0; v < session_->vertexCount(); ++v)
                if (session_->frozen(v)) frozenMoved_ = std::max(frozenMoved_, (session_->mesh()[v] - frozenBefore_[v]).norm());
        } else {
            session_->endDrag(0);
        }
        ctx.document.sealHistory();
        dragging_ = pendingSolve_ = false;
    }

    const PaneView* boxPane(const ToolContext& ctx) const {
        return paneIndex_ < int(ctx.panes.size()) ? &ctx.panes[paneIndex_] : nullptr;
    }

    void solve(ToolContext& ctx, int iterations) {
        if (!pendingSolve_) return;
        const auto start = std::chrono::steady_clock::now();
        session_->dragTo(offset_, iterations);
        updateMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        pendingSolve_ = false;
        commit(ctx, "Mesh IK drag", gesture_);
    }

    // ---- the panel ----------------------------------------------------------------------------

    void drawRegion(ToolContext& ctx) {
        ImGui::TextUnformatted("A ctrl+drag box makes");
        static const char* const kModes[] = {"handles", "freeze", "unfreeze"};
        for (int m = 0; m < 3; ++m) {
            if (m > 0) ImGui::SameLine();
            if (ImGui::RadioButton(kModes[m], regionMode_ == RegionMode(m))) regionMode_ = RegionMode(m);
            ctx.probe.item(std::string("meshik:mode:") + kModes[m]);
        }
        ImGui::Text("%d handles (%d vertices)", int(session_->handles().size()), handleVertices());
        ImGui::SameLine();
        if (ImGui::SmallButton("clear handles")) session_->clearHandles();
        ctx.probe.item("meshik:clear-handles");
        ImGui::Text("%d vertices frozen", session_->frozenCount());
        ImGui::SameLine();
        if (ImGui::SmallButton("unfreeze all")) session_->unfreezeAll();
        ctx.probe.item("meshik:unfreeze-all");
    }

    void drawExamples(ToolContext& ctx) {
        ImGui::Separator();
        // The controls first, so they stay in place as the list grows.
        const Instance& inst = ctx.document.instance(instance_);
        const bool posable = inst.characterPtr() == base_;
        ImGui::BeginDisabled(!posable);
        if (ImGui::Button("Add the current pose")) addCurrentPose(ctx);
        ctx.probe.item("meshik:add-pose");
        ImGui::EndDisabled();
        if (!posable && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
            ImGui::SetTooltip("the mesh shows a mesh IK result: go back to the skinned mesh to pose the skeleton");
        drawClipFrames(ctx);
        ImGui::SetNextItemWidth(-70);
        ImGui::InputTextWithHint("##example", "example .obj or .pose file", &examplePath_);
        ctx.probe.item("meshik:example-path");
        ImGui::SameLine();
        if (ImGui::Button("Add file")) addFile(ctx);
        ctx.probe.item("meshik:add-file");

        const std::vector<std::string> names = session_->spaceNames();
        const std::vector<double> weights = session_->weights();
        ImGui::Text("Examples and weights%s", session_->examples().empty() ? " (none: the rest alone)" : "");
        int remove = -1;
        for (int i = 0; i < int(names.size()); ++i) {
            ImGui::PushID(i);
            const double w = i < int(weights.size()) ? weights[i] : 0.0;
            char value[32];
            std::snprintf(value, sizeof value, weights.empty() ? "-" : "%.3f", w);
            ImGui::ProgressBar(float(std::clamp(w, 0.0, 1.0)), ImVec2(90, 0), value);
            ImGui::SameLine();
            ImGui::TextUnformatted(names[i].c_str());
            if (!session_->examples().empty()) {
                ImGui::SameLine(ImGui::GetContentRegionAvail().x - 10);
                if (ImGui::SmallButton("x")) remove = i;
                ctx.probe.item("meshik:remove:" + std::to_string(i));
            }
            ImGui::PopID();
        }
        if (remove >= 0) session_->removeExample(remove);
    }

    void drawResult(ToolContext& ctx) {
        ImGui::Separator();
        const meshik::SolveReport& r = session_->lastReport();
        if (drags_ > 0 || dragging_) {
            // The time is one frame's update (one step); the steps and the residual are the
            // last solve's: a frame's while dragging, the few more steps of the release after.
            ImGui::Text("update %.1f ms a frame", updateMs_);
            if (session_->spaceNames().size() == 1)
                ImGui::Text("one example (linear), residual %.3g", r.residual);
            else
                ImGui::Text("%s: %d step%s, residual %.3g", dragging_ ? "this frame" : "on release", r.iterations,
                            r.iterations == 1 ? "" : "s", r.residual);
        }
        const bool edited = ours(&ctx.document.instance(instance_).character());
        ImGui::BeginDisabled(!edited);
        if (ImGui::Button("Back to the skinned mesh")) backToSkinned(ctx);
        ctx.probe.item("meshik:back");
        ImGui::EndDisabled();
        ImGui::SetNextItemWidth(-120);
        ImGui::InputTextWithHint("##save", "mesh.obj", &savePath_);
        ctx.probe.item("meshik:save-path");
        ImGui::SameLine();
        if (ImGui::Button("Save mesh (OBJ)")) saveMesh(ctx);
        ctx.probe.item("meshik:save");
    }

    // Frames of the instance's clip (the timeline's) as examples: at its keys, or N evenly
    // spaced from its start to its end, each frame's pose skinned by the instance's method.
    void drawClipFrames(ToolContext& ctx) {
        const ClipPtr& clip = ctx.document.instance(instance_).animation.clip;
        if (!clip) {
            ImGui::TextDisabled("no clip loaded: its frames could be examples");
            return;
        }
        const std::vector<float> keys = meshik::clipKeyFrameTimes(*clip);
        ImGui::Text("Frames of '%s':", clip->name.c_str());
        ImGui::SameLine();
        ImGui::BeginDisabled(keys.empty());
        if (ImGui::Button(("at its " + std::to_string(keys.size()) + " keys").c_str())) addClipFrames(ctx, clip, keys);
        ctx.probe.item("meshik:clip-keys");
        ImGui::EndDisabled();
        // On a line of its own: the count's - and + buttons need the panel's width.
        ImGui::SetNextItemWidth(100);
        if (ImGui::InputInt("##frames", &clipFrames_)) clipFrames_ = std::clamp(clipFrames_, 1, 64);
        ctx.probe.item("meshik:clip-count");
        ImGui::SameLine();
        if (ImGui::Button("frames, evenly spaced"))
            addClipFrames(ctx, clip, meshik::evenlySpacedFrameTimes(*clip, clipFrames_));
        ctx.probe.item("meshik:clip-frames");
    }

    void addClipFrames(ToolContext& ctx, const ClipPtr& clip, const std::vector<float>& times) {
        try {
            const Instance& inst = ctx.document.instance(instance_);
            for (auto& e : meshik::examplesFromClip(base_, clip, times, false, *inst.method))
                session_->addExample(std::move(e));
            ctx.status.info("mesh IK: added " + std::to_string(times.size()) + " frames of '" + clip->name +
                            "' as examples");
        } catch (const std::exception& ex) {
            ctx.status.error(std::string("mesh IK: ") + ex.what());
        }
    }

    int handleVertices() const {
        int n = 0;
        for (const auto& h : session_->handles()) n += int(h.size());
        return n;
    }

    void addCurrentPose(ToolContext& ctx) {
        const Instance& inst = ctx.document.instance(instance_);
        const std::string& path = ctx.document.record(instance_).posePath;
        const std::string label = !path.empty() && ctx.document.record(instance_).savedPose.nearlyEquals(inst.pose(), 0.0f)
                                      ? fileName(path)
                                      : "pose " + std::to_string(session_->examples().size() + 1);
        session_->addExample({label, inst.positions()});
        ctx.status.info("mesh IK: added " + label + " as an example");
    }

    void addFile(ToolContext& ctx) {
        const std::string path = examplePath_;
        try {
            const std::string ext = std::filesystem::path(path).extension().string();
            if (ext == ".pose") {
                const Instance& inst = ctx.document.instance(instance_);
                const Pose pose = readPose(path, base_->skeleton);
                auto e = meshik::examplesFromPoses(base_, std::vector<Pose>{pose}, {fileName(path)}, *inst.method);
                session_->addExample(std::move(e.front()));
            } else {
                Mesh mesh = readObj(path);
                meshik::checkSameConnectivity(base_->mesh, base_->name, mesh, path);
                session_->addExample({fileName(path), std::move(mesh.positions)});
            }
            ctx.status.info("mesh IK: added " + fileName(path) + " as an example");
            examplePath_.clear();
        } catch (const std::exception& ex) {
            ctx.status.error(ex.what());
        }
    }

    void saveMesh(ToolContext& ctx) {
        try {
            const Instance& inst = ctx.document.instance(instance_);
            writeObj(savePath_, inst.positions(), inst.character().mesh.triangles, "marionette mesh IK of " + base_->name);
            ctx.status.info("saved " + savePath_);
        } catch (const std::exception& ex) {
            ctx.status.error(ex.what());
        }
    }

    void report(ToolContext& ctx) {
        ctx.probe.state("meshik", on_ ? "on" : "off");
        static const char* const kModes[] = {"handles", "freeze", "unfreeze"};
        ctx.probe.state("meshik:mode", kModes[int(regionMode_)]);
        if (!session_) return;
        ctx.probe.state("meshik:handles", std::to_string(session_->handles().size()));
        ctx.probe.state("meshik:frozen", std::to_string(session_->frozenCount()));
        ctx.probe.state("meshik:examples", std::to_string(session_->examples().size()));
        ctx.probe.state("meshik:drags", std::to_string(drags_));
        std::string w;
        for (double x : session_->weights()) {
            char s[32];
            std::snprintf(s, sizeof s, "%s%.4f", w.empty() ? "" : ",", x);
            w += s;
        }
        ctx.probe.state("meshik:weights", w.empty() ? "-" : w);
        char moved[32];
        std::snprintf(moved, sizeof moved, "%.3g", frozenMoved_);
        ctx.probe.state("meshik:frozen-moved", moved);
        if (!ctx.probe.enabled() || ctx.panes.empty() || !showsSession(ctx)) return;
        // The mesh's box on screen (the first pane), for a test to aim at.
        const Affine world = ctx.document.instance(instance_).worldMatrix();
        Vec2 lo(1e9f, 1e9f), hi(-1e9f, -1e9f);
        for (const Vec3& v : session_->mesh())
            if (const auto s = ctx.panes.front().toScreen(world * v)) {
                lo = lo.cwiseMin(*s);
                hi = hi.cwiseMax(*s);
            }
        char box[64];
        std::snprintf(box, sizeof box, "%d %d %d %d", int(lo.x()), int(lo.y()), int(hi.x()), int(hi.y()));
        ctx.probe.state("meshik:bounds", box);
        // Where the last handle's first vertex is on screen (the first pane): a test drags it.
        if (!session_->handles().empty()) {
            const Vec3 p = ctx.document.instance(instance_).worldMatrix() * session_->mesh()[session_->handles().back().front()];
            if (const auto s = ctx.panes.front().toScreen(p)) {
                char at[48];
                std::snprintf(at, sizeof at, "%d %d", int(std::lround(s->x())), int(std::lround(s->y())));
                ctx.probe.state("meshik:handle", at);
            }
        }
    }

    bool on_ = false;
    CharacterPtr base_;  // whose rest mesh the features are measured from
    std::unique_ptr<meshik::MeshIkSession> session_;
    std::vector<std::weak_ptr<const Character>> derived_;  // the characters our drags made
    CharacterPtr replaced_;  // the one the last commit replaced (see commit)
    int instance_ = -1;
    const Character* shown_ = nullptr;  // what the session's mesh was last taken from
    std::uint64_t shownRevision_ = 0;
    Pose basePose_;  // the base instance's pose when mesh IK last took it over

    RegionMode regionMode_ = RegionMode::Handles;
    bool boxing_ = false, boxAdds_ = false;
    Vec2 boxFrom_ = Vec2::Zero(), boxTo_ = Vec2::Zero();
    int paneIndex_ = 0;
    std::vector<Vec3> pickPositions_;

    bool dragging_ = false, moved_ = false, pendingSolve_ = false;
    Vec3 grab_ = Vec3::Zero(), grabNormal_ = Vec3::UnitZ(), offset_ = Vec3::Zero();
    Mat3 toCharacter_ = Mat3::Identity();
    std::uint64_t gesture_ = 0;
    std::vector<Vec3> frozenBefore_;
    float frozenMoved_ = 0.0f;
    int drags_ = 0;
    double updateMs_ = 0.0, prepareMs_ = 0.0;

    std::string examplePath_, savePath_ = "mesh-ik.obj";
    int clipFrames_ = 5;  // how many evenly spaced frames of the clip "evenly spaced" adds
};

}  // namespace

std::unique_ptr<Tool> makeMeshIkTool() { return std::make_unique<MeshIkTool>(); }

}  // namespace marionette::app
