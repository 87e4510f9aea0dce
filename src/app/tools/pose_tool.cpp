// Posing in the 3D view: picking, the rotate gizmo and IK drags, for every instance.
//
// Picking. The joint under the cursor is highlighted (a ring, its bones, its name): on the
// skinned mesh the joint the hit point follows most, on the skeleton view a joint's sphere
// or a bone (which picks the joint it turns with). A click selects it, with the joint list's
// rules (ctrl adds or removes, shift selects a range), and makes its instance active.
//
// Rotate mode (the default). The selected joint wears the rotate gizmo: three rings about
// its axes (its own frame, or the world's: `l`) and a trackball inside. Drag a ring to turn
// about its axis, the trackball or anywhere on its limb to turn freely (a drag on another limb
// orbits the camera, as off the character); while dragging, x, y and z constrain the axis and a typed number sets the angle (rotate_gizmo.hpp). The root's
// gizmo also has arrows and a center dot: drag them to move it. Every turn goes through the
// joint's limits.
//
// IK mode (`i`). Drag any joint: the chain above it follows by the solver of the panel, with
// its chain length, iterations and the joint limits; shift+drag moves only that joint (its
// parent turns; the root translates). `p` pins or unpins the joint under the cursor: pinned
// joints are marked and stay where they are. Each frame solves from the last frame's pose,
// so a small move of the mouse makes a small change of pose (no flips).
//
// Every drag is one edit: PoseEdits with one gesture token, merged, sealed at the release;
// Esc cancels it. The pose-edit path is also where auto-key sets keys.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include "app/document/pose_commands.hpp"
#include "app/tools/rotate_gizmo.hpp"
#include "app/tools/tool.hpp"
#include "core/builtin/builtin_limits.hpp"
#include "core/error.hpp"
#include "core/ik/ik_solver.hpp"
#include "core/ik/joint_limits.hpp"
#include "core/io/limits/limits_file.hpp"
#include "core/scene/picking.hpp"
#include "render/skeleton_geometry.hpp"

namespace marionette::app {

namespace {

enum Action { ToggleMode, TogglePin, ToggleFrame };

const KeyBinding kKeys[] = {
    {GLFW_KEY_I, 0, ToggleMode, "i", "pose by IK drags / by the rotate gizmo"},
    {GLFW_KEY_P, 0, TogglePin, "p", "pin or unpin the joint under the cursor (IK keeps it still)"},
    {GLFW_KEY_L, 0, ToggleFrame, "l", "rotate gizmo: the joint's own axes / the world's"},
};

constexpr float kDragStart = 4.0f;   // window units the cursor moves before a press becomes a drag
constexpr float kHandleGrip = 8.0f;  // how near an arrow's end or the center dot grabs it

constexpr unsigned kHover = IM_COL32(255, 225, 60, 255);
constexpr unsigned kPin = IM_COL32(255, 140, 30, 255);
constexpr unsigned kPinRing = IM_COL32(90, 40, 0, 255);
constexpr unsigned kTarget = IM_COL32(255, 80, 200, 255);
constexpr unsigned kAxisColors[3] = {IM_COL32(235, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 140, 255, 255)};
constexpr unsigned kActive = IM_COL32(255, 255, 255, 255);
constexpr unsigned kTrackball = IM_COL32(220, 220, 220, 110);
constexpr unsigned kLimitColors[3] = {IM_COL32(235, 70, 70, 120), IM_COL32(90, 210, 90, 120), IM_COL32(80, 140, 255, 120)};
// Cone and twist limits: the rim of the cone (amber) and the twist arc (violet).
constexpr unsigned kConeColor = IM_COL32(255, 190, 60, 140), kConeDot = IM_COL32(255, 190, 60, 255);
constexpr unsigned kTwistColor = IM_COL32(200, 110, 255, 140), kTwistDot = IM_COL32(200, 110, 255, 255);

Quat rotationOf(const Mat3& m) {
    Mat3 r = m;
    for (int c = 0; c < 3; ++c)
        if (r.col(c).norm() > 0) r.col(c).normalize();
    return Quat(r).normalized();
}

// What a drag does.
enum class DragKind { None, Pending, Rotate, MoveRoot, Ik, Orbit };

class PoseTool final : public Tool {
public:
    const char* name() const override { return "Pose"; }
    std::span<const KeyBinding> keys() const override { return kKeys; }

    void onKey(ToolContext& ctx, int action) override {
        if (action == ToggleMode) {
            ik_ = !ik_;
            ctx.status.info(ik_ ? "IK: drag a joint and its chain follows (shift: only that joint; p: pin)"
                                : "Rotate: drag a ring of the selected joint's gizmo, or its limb to turn it freely");
        }
        if (action == ToggleFrame) frame_ = frame_ == GizmoFrame::Local ? GizmoFrame::World : GizmoFrame::Local;
        if (action == TogglePin) togglePin(ctx);
    }

    bool onInput(ToolContext& ctx, const InputEvent& e) override {
        if (ctx.document.sceneRevision() != sceneRevision_) resetForScene(ctx);
        if (drag_ != DragKind::None) return dragInput(ctx, e);
        if (e.kind == InputEvent::Move) {
            hover_ = pick(ctx, e.x, e.y);
            return false;
        }
        if (e.kind == InputEvent::Button && e.pressed && e.code == GLFW_MOUSE_BUTTON_LEFT) return press(ctx, e);
        return false;
    }

    void update(ToolContext& ctx) override {
        if (ctx.document.sceneRevision() != sceneRevision_) resetForScene(ctx);
        if (!ctx.probe.enabled()) return;
        const Document& doc = ctx.document;
        ctx.probe.state("pose-mode", ik_ ? "ik" : "rotate");
        ctx.probe.state("pose-frame", frame_ == GizmoFrame::Local ? "local" : "world");
        ctx.probe.state("hover", hover_ ? jointName(doc, *hover_) : "-");
        std::string pins;
        for (const JointRef& p : pins_) pins += (pins.empty() ? "" : ",") + jointName(doc, p);
        ctx.probe.state("pins", pins.empty() ? "-" : pins);
        ctx.probe.state("drag", dragLabel());
        // Where each joint of the active instance appears in the first pane, for window tests,
        // and where each lies (character space).
        const int active = doc.activeInstance();
        if (active < 0 || ctx.panes.empty()) return;
        const Instance& instance = doc.instance(active);
        const Skeleton& s = instance.character().skeleton;
        const AffineList& world = instance.jointWorld();
        for (int j = 0; j < s.size(); ++j) {
            char text[96];
            if (const auto p = ctx.panes.front().toScreen(instance.worldMatrix() * world[j].translation())) {
                std::snprintf(text, sizeof text, "%.0f %.0f", p->x(), p->y());
                ctx.probe.state("screen:" + s.joint(j).name, text);
            }
            const Vec3 at = world[j].translation();
            std::snprintf(text, sizeof text, "%.6f %.6f %.6f", at.x(), at.y(), at.z());
            ctx.probe.state("position:" + s.joint(j).name, text);
        }
    }

    void drawPanel(ToolContext& ctx) override {
        if (ImGui::RadioButton("Rotate", !ik_)) ik_ = false;
        ctx.probe.item("pose:rotate");
        ImGui::SameLine();
        if (ImGui::RadioButton("IK drag", ik_)) ik_ = true;
        ctx.probe.item("pose:ik");
        ImGui::SameLine();
        ImGui::TextDisabled("(i)");
        if (!ik_) {
            ImGui::TextUnformatted("Gizmo axes:");
            ImGui::SameLine();
            if (ImGui::RadioButton("joint's", frame_ == GizmoFrame::Local)) frame_ = GizmoFrame::Local;
            ImGui::SameLine();
            if (ImGui::RadioButton("world", frame_ == GizmoFrame::World)) frame_ = GizmoFrame::World;
            ImGui::SameLine();
            ImGui::TextDisabled("(l)");
            ImGui::TextWrapped("Drag a ring, or the limb to turn freely; x y z constrain, a typed number sets the angle.");
        } else {
            drawIkSettings(ctx);
        }
        drawLimits(ctx);
        drawPins(ctx);
    }

    void drawOverlay(ToolContext& ctx, const Overlay& overlay) override {
        const Document& doc = ctx.document;
        const PaneView& pane = overlay.pane();
        if (&pane.scene() != &doc.scene()) return;
        for (const JointRef& p : pins_) {
            const Vec3 at = placed(doc, p);
            overlay.dot(at, 7.0f, kPinRing);
            overlay.dot(at, 5.0f, kPin);
        }
        if (hover_ && drag_ == DragKind::None) drawHover(doc, overlay, *hover_);
        if (!ik_ || drag_ == DragKind::Rotate || drag_ == DragKind::MoveRoot) {
            drawGizmo(ctx, overlay);
            drawLimitArcs(ctx, overlay);
        }
        if (drag_ == DragKind::Ik) {
            overlay.line(placed(doc, ikJoint_), ikTargetWorld_, kTarget, 1.5f);
            const auto c = pane.toScreen(ikTargetWorld_);
            if (c) {
                ImDrawList* list = overlay.drawList();
                list->AddLine(ImVec2(c->x() - 8, c->y()), ImVec2(c->x() + 8, c->y()), kTarget, 2.0f);
                list->AddLine(ImVec2(c->x(), c->y() - 8), ImVec2(c->x(), c->y() + 8), kTarget, 2.0f);
                list->AddCircle(ImVec2(c->x(), c->y()), 6.0f, kTarget, 0, 1.5f);
            }
        }
    }

private:
    // ---- picking ------------------------------------------------------------------------

    // The joint under window point (x, y) in a pane that shows the document's scene.
    std::optional<JointRef> pick(ToolContext& ctx, double x, double y) {
        const PaneView* pane = ctx.paneAt(x, y);
        if (!pane || &pane->scene() != &ctx.document.scene()) return std::nullopt;
        const app::Ray r = pane->rayThrough(float(x), float(y));
        const marionette::Ray ray{r.origin, r.direction};
        const render::ViewOptions& v = ctx.view;
        std::optional<PickHit> hit;
        if (v.showSkeleton) {
            hit = picker_.pickSkeleton(pane->scene(), ray, [&](const Instance& i) {
                const render::SkeletonSizes s = render::skeletonSizes(i.character().skeleton);
                return SkeletonPickSizes{v.jointRadius > 0 ? v.jointRadius : s.jointRadius,
                                         v.boneHalfWidth > 0 ? v.boneHalfWidth : s.boneHalfWidth};
            });
        }
        if (!hit && v.showMesh) hit = picker_.pickMesh(pane->scene(), ray, pane->spec().method);
        if (!hit || hit->joint.joint < 0) return std::nullopt;
        return hit->joint;
    }

    static std::string jointName(const Document& doc, JointRef j) {
        if (j.instance < 0 || j.instance >= doc.instanceCount()) return "?";
        const std::string& name = doc.instance(j.instance).character().skeleton.joint(j.joint).name;
        return doc.instanceCount() > 1 ? doc.instance(j.instance).name + ":" + name : name;
    }

    // A joint's world place (its instance's placement applied).
    static Vec3 placed(const Document& doc, JointRef j) {
        const Instance& i = doc.instance(j.instance);
        return i.worldMatrix() * i.jointWorld()[j.joint].translation();
    }
    static Affine placedFrame(const Document& doc, JointRef j) {
        const Instance& i = doc.instance(j.instance);
        return i.worldMatrix() * i.jointWorld()[j.joint];
    }

    // The joint the gizmo is on: the active instance's last selected joint.
    std::optional<JointRef> gizmoJoint(const Document& doc) const {
        const std::vector<JointRef>& selected = doc.selection().joints();
        for (auto it = selected.rbegin(); it != selected.rend(); ++it)
            if (it->instance == doc.activeInstance() && it->instance < doc.instanceCount()) return *it;
        return std::nullopt;
    }

    // ---- pressing and dragging -----------------------------------------------------------

    bool press(ToolContext& ctx, const InputEvent& e) {
        const PaneView* pane = ctx.paneAt(e.x, e.y);
        if (!pane || &pane->scene() != &ctx.document.scene()) return false;
        paneRect_ = pane->rect();
        pressAt_ = Vec2(float(e.x), float(e.y));
        pressMods_ = e.mods;
        // The gizmo's handles come first: they lie over the limb.
        if (!ik_) {
            if (const auto joint = gizmoJoint(ctx.document)) {
                if (startRootMove(ctx, *pane, *joint)) return true;
                const RotateGizmo g = RotateGizmo::at(*pane, placedFrame(ctx.document, *joint), frame_);
                const GizmoGrip grip = g.grip(*pane, pressAt_.x(), pressAt_.y());
                if (grip != GizmoGrip::None) {
                    startRotate(ctx, *pane, *joint, grip);
                    return true;
                }
            }
        }
        const std::optional<JointRef> hit = pick(ctx, e.x, e.y);
        if (!hit) return false;  // the camera's
        pressed_ = *hit;
        drag_ = DragKind::Pending;
        // In rotate mode a drag on the selected joint's limb turns it freely; a drag anywhere
        // else on the character orbits the camera, as a left-drag does off it (a click still
        // selects).
        const std::optional<JointRef> selected = gizmoJoint(ctx.document);
        orbitIfDragged_ = !ik_ && !(selected && *selected == *hit);
        return true;
    }

    bool dragInput(ToolContext& ctx, const InputEvent& e) {
        const PaneView* pane = paneOf(ctx);
        if (e.kind == InputEvent::Key) {
            if (e.pressed) dragKey(ctx, e.code);
            return true;  // nothing else acts on keys mid-drag
        }
        if (e.kind == InputEvent::Button && !e.pressed && e.code == GLFW_MOUSE_BUTTON_LEFT) {
            if (drag_ == DragKind::Pending) click(ctx);
            else finish(ctx);
            return true;
        }
        if (e.kind != InputEvent::Move || !pane) return true;
        const Vec2 at(float(e.x), float(e.y));
        if (drag_ == DragKind::Pending) {
            if ((at - pressAt_).norm() < kDragStart) return true;
            if (orbitIfDragged_) {
                drag_ = DragKind::Orbit;
                orbitFrom_ = pressAt_;
            } else {
                begin(ctx, *pane);
                if (drag_ == DragKind::Pending) return true;
            }
        }
        if (drag_ == DragKind::Orbit) {
            // The camera wants framebuffer pixels, the events are in window units.
            const float scale = float(pane->viewport().width) / std::max(pane->rect().width(), 1.0f);
            ctx.camera.drag(render::MouseButton::Left, (at.x() - orbitFrom_.x()) * scale, (at.y() - orbitFrom_.y()) * scale,
                            pane->viewport());
            orbitFrom_ = at;
            return true;
        }
        if (drag_ == DragKind::Rotate) {
            gizmo_.moveTo(at, *pane);
            applyRotation(ctx);
        } else if (drag_ == DragKind::MoveRoot) {
            applyRootMove(ctx, *pane, at);
        } else if (drag_ == DragKind::Ik) {
            ikStep(ctx, *pane, at);
        }
        return true;
    }

    // A press on a joint that moved far enough: a free turn of it (rotate mode) or an IK drag.
    void begin(ToolContext& ctx, const PaneView& pane) {
        Document& doc = ctx.document;
        doc.selection().set({pressed_});
        doc.selection().setInstance(pressed_.instance);
        if (!ik_) {
            startRotate(ctx, pane, pressed_, GizmoGrip::Trackball);
            return;
        }
        startIk(ctx, pane, pressed_);
    }

    void click(ToolContext& ctx) {
        const ClickModifiers mods{(pressMods_ & GLFW_MOD_SHIFT) != 0, (pressMods_ & GLFW_MOD_CONTROL) != 0};
        ctx.document.selection().click(pressed_, mods, ctx.document.instance(pressed_.instance).character().skeleton.topologicalOrder());
        drag_ = DragKind::None;
    }

    void dragKey(ToolContext& ctx, int key) {
        if (key == GLFW_KEY_ESCAPE) {
            cancel(ctx);
            return;
        }
        if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER) {
            finish(ctx);
            return;
        }
        if (drag_ != DragKind::Rotate) return;
        if (key == GLFW_KEY_X || key == GLFW_KEY_Y || key == GLFW_KEY_Z) gizmo_.constrain(key - GLFW_KEY_X);
        else if (key == GLFW_KEY_BACKSPACE) gizmo_.backspace();
        else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) gizmo_.type(char('0' + key - GLFW_KEY_0));
        else if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) gizmo_.type(char('0' + key - GLFW_KEY_KP_0));
        else if (key == GLFW_KEY_PERIOD || key == GLFW_KEY_KP_DECIMAL) gizmo_.type('.');
        else if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) gizmo_.type('-');
        applyRotation(ctx);
    }

    const PaneView* paneOf(const ToolContext& ctx) const {
        for (const PaneView& p : ctx.panes)
            if (p.rect().x0 == paneRect_.x0 && p.rect().y0 == paneRect_.y0) return &p;
        return ctx.panes.empty() ? nullptr : &ctx.panes.front();
    }

    void startEdit(ToolContext& ctx, JointRef joint, std::string label) {
        Document& doc = ctx.document;
        editJoint_ = joint;
        startPose_ = doc.instance(joint.instance).pose();
        gesture_ = doc.newGesture();
        label_ = std::move(label);
    }

    void finish(ToolContext& ctx) {
        if (drag_ == DragKind::None) return;
        if (drag_ != DragKind::Pending && drag_ != DragKind::Orbit) ctx.document.sealHistory();
        drag_ = DragKind::None;
        hover_.reset();
    }

    void cancel(ToolContext& ctx) {
        if (drag_ != DragKind::Pending && drag_ != DragKind::None && drag_ != DragKind::Orbit) {
            // Back to where the drag began: merged into the drag's edit, which then changes nothing.
            ctx.document.perform(PoseEdit::toPose(ctx.document, editJoint_.instance, startPose_, label_, gesture_));
            ctx.document.sealHistory();
            ctx.status.info("cancelled");
        }
        drag_ = DragKind::None;
    }

    // ---- rotating -------------------------------------------------------------------------

    void startRotate(ToolContext& ctx, const PaneView& pane, JointRef joint, GizmoGrip grip) {
        const Document& doc = ctx.document;
        const Affine frame = placedFrame(doc, joint);
        const RotateGizmo g = RotateGizmo::at(pane, frame, frame_);
        const RotateGizmo local = RotateGizmo::at(pane, frame, GizmoFrame::Local);
        gizmo_ = GizmoDrag(g, grip, frame_, pressAt_, pane, local.axes);
        const Instance& i = doc.instance(joint.instance);
        frameRotation_ = rotationOf(i.jointWorld()[joint.joint].linear());
        placement_ = rotationOf(i.worldMatrix().linear());
        startEdit(ctx, joint, "Rotate " + i.character().skeleton.joint(joint.joint).name);
        drag_ = DragKind::Rotate;
    }

    void applyRotation(ToolContext& ctx) {
        Document& doc = ctx.document;
        const Instance& i = doc.instance(editJoint_.instance);
        // The world turn, in the character's space, applied to the joint's frame as it was at the press.
        const Quat inCharacter = placement_.conjugate() * gizmo_.rotation() * placement_;
        Transform t = startPose_[editJoint_.joint];
        t.rotation = (t.rotation * (frameRotation_.conjugate() * inCharacter * frameRotation_)).normalized();
        if (const JointLimits* l = limitsFor(i.character())) t.rotation = l->clamp(editJoint_.joint, t.rotation);
        doc.perform(PoseEdit::oneJoint(doc, editJoint_, t, label_, gesture_));
        ctx.status.info(label_ + ": " + gizmo_.describe());
    }

    // The root's gizmo: arrows along its axes and a dot at its center move it.
    bool startRootMove(ToolContext& ctx, const PaneView& pane, JointRef joint) {
        const Document& doc = ctx.document;
        const Instance& instance = doc.instance(joint.instance);
        if (joint.joint != instance.character().skeleton.root()) return false;
        const RotateGizmo g = RotateGizmo::at(pane, placedFrame(doc, joint), frame_);
        int axis = -2;
        const auto center = pane.toScreen(g.center);
        if (center && (*center - pressAt_).norm() < kHandleGrip) axis = -1;
        for (int a = 0; a < 3 && axis == -2; ++a) {
            const auto tip = pane.toScreen(g.center + 1.35f * g.radius * g.axes.col(a));
            if (tip && (*tip - pressAt_).norm() < kHandleGrip) axis = a;
        }
        if (axis == -2) return false;
        moveAxis_ = axis;
        moveStart_ = g.center;
        moveDirection_ = axis >= 0 ? Vec3(g.axes.col(axis)) : Vec3::Zero();
        moveOrigin_ = movePoint(pane, pressAt_);
        startEdit(ctx, joint, "Move " + instance.character().skeleton.joint(joint.joint).name);
        drag_ = DragKind::MoveRoot;
        return true;
    }

    // Where the cursor's ray meets what the handle slides on: the axis line, or the plane
    // through the root facing the camera.
    Vec3 movePoint(const PaneView& pane, const Vec2& at) const {
        const app::Ray r = pane.rayThrough(at.x(), at.y());
        if (moveAxis_ < 0) {
            const Vec3 n = (pane.eye() - moveStart_).normalized();
            const float denominator = r.direction.dot(n);
            if (std::abs(denominator) < 1e-6f) return moveStart_;
            return r.at((moveStart_ - r.origin).dot(n) / denominator);
        }
        // The point of the axis line nearest the ray.
        const Vec3 w = moveStart_ - r.origin;
        const float b = moveDirection_.dot(r.direction), d = moveDirection_.dot(w), e = r.direction.dot(w);
        const float denominator = 1.0f - b * b;
        if (denominator < 1e-6f) return moveStart_;
        return moveStart_ + ((b * e - d) / denominator) * moveDirection_;
    }

    void applyRootMove(ToolContext& ctx, const PaneView& pane, const Vec2& at) {
        Document& doc = ctx.document;
        const Instance& i = doc.instance(editJoint_.instance);
        const Vec3 world = movePoint(pane, at) - moveOrigin_;
        Transform t = startPose_[editJoint_.joint];
        t.translation += i.worldMatrix().linear().inverse() * world;
        doc.perform(PoseEdit::oneJoint(doc, editJoint_, t, label_, gesture_));
    }

    // ---- IK -------------------------------------------------------------------------------

    void startIk(ToolContext& ctx, const PaneView& pane, JointRef joint) {
        const Document& doc = ctx.document;
        const Instance& instance = doc.instance(joint.instance);
        const Skeleton& s = instance.character().skeleton;
        const bool alone = (pressMods_ & GLFW_MOD_SHIFT) != 0;
        if (std::find(pins_.begin(), pins_.end(), joint) != pins_.end()) {
            ctx.status.warning(s.joint(joint.joint).name + " is pinned: unpin it (p) to drag it");
            drag_ = DragKind::None;
            return;
        }
        ikJoint_ = joint;
        ikStart_ = placed(doc, joint);
        ikTargetWorld_ = ikStart_;
        ikGrab_ = ikStart_;
        // The drag slides in the plane through the joint facing the camera; the grab is where
        // the press's ray met it, so the joint keeps its offset from the cursor.
        ikNormal_ = (pane.eye() - ikStart_).normalized();
        ikGrab_ = planePoint(pane, pressAt_);
        problem_ = IkProblem{};
        IkGoal goal;
        goal.effector = joint.joint;
        goal.target = instance.jointWorld()[joint.joint].translation();
        problem_.goals.push_back(goal);
        for (const JointRef& p : pins_)
            if (p.instance == joint.instance && p.joint != joint.joint) problem_.pins.push_back(p.joint);
        problem_.limits = limitsFor(instance.character());
        IkSettings& settings = problem_.settings;
        const bool root = joint.joint == s.root();
        const IkSolverInfo* info = &ikSolvers()[solver_];
        settings.chainLength = alone ? 1 : (info->fixedChain > 0 ? info->fixedChain : chain_);
        if (root) info = findIkSolver("dls");  // the root moves (translation): only DLS moves it
        settings.translateRoot = moveRoot_ || root;
        settings.iterations = iterations_;
        settings.softness = info->fixedChain > 0 ? softness_ : 0.0f;
        settings.tolerance = 1e-4f * skeletonSize(s);
        if (alone && root) settings.chainLength = -1;  // shift on the root: a plain move, no IK
        solverInfo_ = info;
        startEdit(ctx, joint, "IK drag " + s.joint(joint.joint).name);
        drag_ = DragKind::Ik;
    }

    Vec3 planePoint(const PaneView& pane, const Vec2& at) const {
        const app::Ray r = pane.rayThrough(at.x(), at.y());
        const float denominator = r.direction.dot(ikNormal_);
        if (std::abs(denominator) < 1e-6f) return ikStart_;
        return r.at((ikStart_ - r.origin).dot(ikNormal_) / denominator);
    }

    void ikStep(ToolContext& ctx, const PaneView& pane, const Vec2& at) {
        Document& doc = ctx.document;
        const Instance& instance = doc.instance(ikJoint_.instance);
        ikTargetWorld_ = ikStart_ + (planePoint(pane, at) - ikGrab_);
        const Vec3 target = instance.worldMatrix().inverse() * ikTargetWorld_;
        Pose pose = instance.pose();  // the last frame's: each frame starts where the last ended
        if (problem_.settings.chainLength < 0) {
            // Shift on the root: it moves to follow the cursor, nothing else turns.
            pose[ikJoint_.joint].translation =
                startPose_[ikJoint_.joint].translation + (target - (instance.worldMatrix().inverse() * ikStart_));
        } else {
            problem_.goals[0].target = target;
            AffineList world = instance.jointWorld();
            std::unique_ptr<IkSolver>& solver = solvers_[solverInfo_->id];
            if (!solver) solver = solverInfo_->make();
            const IkReport& r = solver->solve(instance.character().skeleton, problem_, pose, world);
            char text[160];
            std::snprintf(text, sizeof text, "%s (%s): %.2g from the target, %d iterations", label_.c_str(),
                          solverInfo_->id, r.goals[0].distance, r.iterations);
            ctx.status.info(text);
        }
        doc.perform(PoseEdit::toPose(doc, ikJoint_.instance, pose, label_, gesture_));
    }

    void togglePin(ToolContext& ctx) {
        std::optional<JointRef> joint = hover_;
        if (!joint) joint = gizmoJoint(ctx.document);
        if (!joint) {
            ctx.status.info("p pins the joint under the cursor");
            return;
        }
        const auto it = std::find(pins_.begin(), pins_.end(), *joint);
        const std::string name = jointName(ctx.document, *joint);
        if (it != pins_.end()) {
            pins_.erase(it);
            ctx.status.info("unpinned " + name);
        } else {
            pins_.push_back(*joint);
            ctx.status.info("pinned " + name + ": IK drags keep it where it is");
        }
    }

    // ---- limits -------------------------------------------------------------------------

    const JointLimits* limitsFor(const Character& c) {
        if (!useLimits_) return nullptr;
        auto it = limits_.find(&c);
        if (it == limits_.end()) {
            Limits entry;
            if (std::optional<JointLimits> builtin = builtinLimits(c)) {
                entry.limits = std::move(*builtin);
                entry.source = "built-in " + c.name + " limits";
            }
            it = limits_.emplace(&c, std::move(entry)).first;
        }
        return it->second.limits.empty() ? nullptr : &it->second.limits;
    }

    void drawLimits(ToolContext& ctx) {
        ImGui::Separator();
        ImGui::Checkbox("Joint limits", &useLimits_);
        ctx.probe.item("pose:limits");
        const int active = ctx.document.activeInstance();
        if (active < 0) return;
        const Character& c = ctx.document.instance(active).character();
        limitsFor(c);
        const auto it = limits_.find(&c);
        ImGui::SameLine();
        ImGui::TextDisabled("%s", it != limits_.end() && !it->second.source.empty() ? it->second.source.c_str() : "none");
        ImGui::SetNextItemWidth(-70);
        ImGui::InputTextWithHint("##limits", "file.limits", &limitsPath_);
        ImGui::SameLine();
        if (ImGui::Button("Load##limits") && !limitsPath_.empty()) {
            try {
                Limits entry;
                entry.limits = readLimits(limitsPath_, c.skeleton);
                entry.source = limitsPath_;
                limits_[&c] = std::move(entry);
                useLimits_ = true;
                ctx.status.info("limits from " + limitsPath_);
            } catch (const std::exception& e) {
                ctx.status.error(e.what());
            }
        }
    }

    void drawIkSettings(ToolContext& ctx) {
        const auto solvers = ikSolvers();
        ImGui::SetNextItemWidth(-80);
        if (ImGui::BeginCombo("Solver", solvers[solver_].label)) {
            for (std::size_t k = 0; k < solvers.size(); ++k)
                if (ImGui::Selectable(solvers[k].label, int(k) == solver_)) solver_ = int(k);
            ImGui::EndCombo();
        }
        ctx.probe.item("pose:solver");
        const IkSolverInfo& info = solvers[solver_];
        if (info.fixedChain > 0) {
            ImGui::TextDisabled("chain: %d joints", info.fixedChain);
            ImGui::SetNextItemWidth(-80);
            ImGui::SliderFloat("Softness", &softness_, 0.0f, 0.3f, "%.2f");
        } else {
            ImGui::SetNextItemWidth(-80);
            ImGui::SliderInt("Chain", &chain_, 0, 12, chain_ == 0 ? "to the root" : "%d joints");
            ctx.probe.item("pose:chain");
        }
        ImGui::SetNextItemWidth(-80);
        ImGui::SliderInt("Iterations", &iterations_, 0, 500, iterations_ == 0 ? "default" : "%d");
        if (info.allGoalsAtOnce) ImGui::Checkbox("Move the root too", &moveRoot_);
        ImGui::TextWrapped("Drag a joint: its chain follows. Shift+drag: only that joint. p: pin or unpin the joint "
                           "under the cursor.");
    }

    void drawPins(ToolContext& ctx) {
        if (pins_.empty()) return;
        ImGui::Separator();
        ImGui::TextUnformatted("Pinned:");
        for (std::size_t k = 0; k < pins_.size();) {
            ImGui::PushID(int(k));
            ImGui::Bullet();
            ImGui::SameLine();
            ImGui::TextUnformatted(jointName(ctx.document, pins_[k]).c_str());
            ImGui::SameLine();
            const bool unpin = ImGui::SmallButton("unpin");
            ImGui::PopID();
            if (unpin) pins_.erase(pins_.begin() + long(k));
            else ++k;
        }
        if (ImGui::SmallButton("Unpin all")) pins_.clear();
    }

    // ---- drawing --------------------------------------------------------------------------

    void drawHover(const Document& doc, const Overlay& overlay, JointRef j) const {
        const Instance& i = doc.instance(j.instance);
        const Skeleton& s = i.character().skeleton;
        const Vec3 at = placed(doc, j);
        // The bones that turn with it, and the ring at the joint.
        for (int c : s.children(j.joint)) overlay.line(at, placed(doc, {j.instance, c}), kHover, 4.0f);
        overlay.ring(at, 9.0f, kHover, 2.5f);
        const std::string label = jointName(doc, j);
        if (const auto p = overlay.pane().toScreen(at))
            overlay.drawList()->AddText(ImVec2(p->x() + 12, p->y() - 20), kHover, label.c_str());
    }

    void drawGizmo(ToolContext& ctx, const Overlay& overlay) const {
        const Document& doc = ctx.document;
        const std::optional<JointRef> joint = drag_ == DragKind::Rotate || drag_ == DragKind::MoveRoot ? editJoint_ : gizmoJoint(doc);
        if (!joint) return;
        const PaneView& pane = overlay.pane();
        const RotateGizmo g = RotateGizmo::at(pane, placedFrame(doc, *joint), drag_ == DragKind::Rotate ? gizmo_.frame() : frame_);
        const int grabbed = drag_ == DragKind::Rotate && gizmo_.grip() != GizmoGrip::Trackball
                                ? int(gizmo_.grip()) - int(GizmoGrip::X)
                                : -1;
        overlay.ring(g.center, RotateGizmo::kScreenRadius, kTrackball, 1.0f);
        for (int a = 0; a < 3; ++a) {
            const std::vector<Vec3> points = g.ring(a);
            overlay.polyline(points, a == grabbed ? kActive : kAxisColors[a], true, a == grabbed ? 3.5f : 2.0f);
        }
        if (drag_ == DragKind::Rotate) {
            const Vec3 axis = gizmo_.axis();
            overlay.line(g.center - 1.2f * g.radius * axis, g.center + 1.2f * g.radius * axis, kActive, 1.0f);
            if (const auto p = pane.toScreen(g.center))
                overlay.drawList()->AddText(ImVec2(p->x() + RotateGizmo::kScreenRadius, p->y() + 8), kActive,
                                            gizmo_.describe().c_str());
        }
        // The root: arrows and a center dot to move it.
        if (joint->joint == doc.instance(joint->instance).character().skeleton.root()) {
            for (int a = 0; a < 3; ++a) {
                const Vec3 tip = g.center + 1.35f * g.radius * g.axes.col(a);
                overlay.line(g.center + g.radius * g.axes.col(a), tip, kAxisColors[a], 2.5f);
                overlay.dot(tip, 5.0f, kAxisColors[a]);
            }
            overlay.dot(g.center, 5.0f, kActive);
        }
    }

    // The gizmo's joint's Euler ranges, as arcs just outside its rings: each angle's range
    // about that angle's own axis (z about the rest frame's z, y about the z-turned y, x
    // last), with a dot where the joint is now.
    void drawLimitArcs(ToolContext& ctx, const Overlay& overlay) {
        const Document& doc = ctx.document;
        const std::optional<JointRef> joint = drag_ == DragKind::Rotate ? editJoint_ : gizmoJoint(doc);
        if (!joint) return;
        const Instance& instance = doc.instance(joint->instance);
        const JointLimits* limits = limitsFor(instance.character());
        if (limits && (*limits)[joint->joint].kind == JointLimit::Kind::SwingTwist) {
            drawConeAndTwist(doc, overlay, *joint, *limits);
            return;
        }
        ik::Vec3d lo, hi;
        if (!limits || !limits->eulerRange(joint->joint, lo, hi)) return;
        const Quat local = instance.pose()[joint->joint].rotation;
        const Vec3 now = limits->nearestEuler(joint->joint, ik::Quatd(local.cast<double>())).cast<float>();
        const Affine frame = placedFrame(doc, *joint);
        const Mat3 parent = frame.rotation() * local.toRotationMatrix().transpose();
        const Mat3 rest = parent * limits->restRotation(joint->joint).cast<float>().toRotationMatrix();
        const Mat3 z = Eigen::AngleAxisf(now.z(), Vec3::UnitZ()).toRotationMatrix();
        const Mat3 y = Eigen::AngleAxisf(now.y(), Vec3::UnitY()).toRotationMatrix();
        const Mat3 x = Eigen::AngleAxisf(now.x(), Vec3::UnitX()).toRotationMatrix();
        // Each angle's axis, and a direction across it that turns with that angle alone.
        const Vec3 axes[3] = {rest * z * y * Vec3::UnitX(), rest * z * Vec3::UnitY(), rest * Vec3::UnitZ()};
        const Vec3 across[3] = {rest * z * y * x * Vec3::UnitY(), rest * z * y * Vec3::UnitX(), rest * z * Vec3::UnitX()};
        const RotateGizmo g = RotateGizmo::at(overlay.pane(), frame, frame_);
        for (int a = 0; a < 3; ++a) {
            if (hi[a] - lo[a] >= 2.0 * 3.14159265358979) continue;  // no limit on this angle
            const LimitArc arc = limitArc(g.center, 1.12f * g.radius, axes[a].normalized(), across[a].normalized(), now[a],
                                          float(lo[a]), float(hi[a]));
            overlay.polyline(arc.points, kLimitColors[a], false, 5.0f);
            overlay.dot(arc.now, 4.0f, kAxisColors[a]);
        }
    }

    // A swing cone and twist range on the gizmo, in the Euler arcs' style: the cone's rim on
    // the sphere just outside the rings, about the bone's rest direction (where the bone may
    // point), a dot where it points now; and the twist range as an arc about the bone, with
    // a dot at the twist it has now.
    void drawConeAndTwist(const Document& doc, const Overlay& overlay, const JointRef& joint, const JointLimits& limits) {
        const Instance& instance = doc.instance(joint.instance);
        const JointLimit& limit = limits[joint.joint];
        const Quat local = instance.pose()[joint.joint].rotation;
        const Affine frame = placedFrame(doc, joint);
        const Mat3 turned = frame.rotation();
        const Mat3 rest = turned * local.toRotationMatrix().transpose() * limits.restRotation(joint.joint).cast<float>().toRotationMatrix();
        const Vec3 axis = limits.twistAxis(joint.joint);
        const Vec3 restBone = (rest * axis).normalized(), bone = (turned * axis).normalized();
        const RotateGizmo g = RotateGizmo::at(overlay.pane(), frame, frame_);
        constexpr float kDegree = 3.14159265358979f / 180.0f;
        if (limit.swingDegrees < 180.0f) {
            overlay.polyline(swingConeRim(g.center, 1.12f * g.radius, restBone, limit.swingDegrees * kDegree), kConeColor, true, 5.0f);
            overlay.line(g.center, g.center + 1.12f * g.radius * restBone, kConeColor, 1.5f);
            overlay.dot(g.center + 1.12f * g.radius * bone, 4.0f, kConeDot);
        }
        if (limit.twistMaxDegrees - limit.twistMinDegrees < 360.0f) {
            // A direction across the bone that turns with the twist alone.
            const Vec3 across = (turned * ik::anyPerpendicular(axis.cast<double>()).cast<float>()).normalized();
            const float now = float(limits.twistRadians(joint.joint, ik::Quatd(local.cast<double>())));
            const LimitArc arc = limitArc(g.center + 0.35f * g.radius * bone, 0.8f * g.radius, bone, across, now,
                                          limit.twistMinDegrees * kDegree, limit.twistMaxDegrees * kDegree);
            overlay.polyline(arc.points, kTwistColor, false, 5.0f);
            overlay.dot(arc.now, 4.0f, kTwistDot);
        }
    }

    std::string dragLabel() const {
        switch (drag_) {
            case DragKind::None: return "none";
            case DragKind::Pending: return "pending";
            case DragKind::Rotate: return "rotate";
            case DragKind::MoveRoot: return "move";
            case DragKind::Ik: return "ik";
            case DragKind::Orbit: return "orbit";
        }
        return "none";
    }

    void resetForScene(ToolContext& ctx) {
        sceneRevision_ = ctx.document.sceneRevision();
        pins_.clear();
        hover_.reset();
        drag_ = DragKind::None;
        picker_ = ScenePicker{};
        limits_.clear();
    }

    struct Limits {
        JointLimits limits;
        std::string source;
    };

    bool ik_ = false;
    GizmoFrame frame_ = GizmoFrame::Local;
    std::uint64_t sceneRevision_ = 0;
    ScenePicker picker_;
    std::optional<JointRef> hover_;
    std::vector<JointRef> pins_;

    // The drag in progress.
    DragKind drag_ = DragKind::None;
    ScreenRect paneRect_;
    Vec2 pressAt_ = Vec2::Zero();
    bool orbitIfDragged_ = false;  // a press on a limb other than the selected joint's
    Vec2 orbitFrom_ = Vec2::Zero();
    int pressMods_ = 0;
    JointRef pressed_, editJoint_;
    Pose startPose_;
    std::uint64_t gesture_ = 0;
    std::string label_;
    GizmoDrag gizmo_;
    Quat frameRotation_ = Quat::Identity(), placement_ = Quat::Identity();
    int moveAxis_ = -1;
    Vec3 moveStart_ = Vec3::Zero(), moveDirection_ = Vec3::Zero(), moveOrigin_ = Vec3::Zero();
    JointRef ikJoint_;
    Vec3 ikStart_ = Vec3::Zero(), ikGrab_ = Vec3::Zero(), ikNormal_ = Vec3::UnitZ(), ikTargetWorld_ = Vec3::Zero();
    IkProblem problem_;
    const IkSolverInfo* solverInfo_ = nullptr;
    std::map<std::string, std::unique_ptr<IkSolver>> solvers_;

    // The panel's settings.
    int solver_ = int(findIkSolver("dls") - ikSolvers().data());  // damped least squares: any chain, pins held
    int chain_ = 3;  // for a wrist: the elbow, shoulder and chest turn (0: up to the root)
    int iterations_ = 0;
    float softness_ = 0.05f;
    bool moveRoot_ = false;
    bool useLimits_ = true;
    std::string limitsPath_;
    std::map<const Character*, Limits> limits_;
};

}  // namespace

std::unique_ptr<Tool> makePoseTool() { return std::make_unique<PoseTool>(); }

}  // namespace marionette::app
