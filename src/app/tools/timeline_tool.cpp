// The timeline: play, scrub and key the active instance's clip (Instance::animation).
//
//   transport  play/pause (space), a frame back or forward (left, right), start and end (home,
//              end), loop, fps, speed; the playhead is Document::time, not an edit
//   keys       k keys the selected joints at the playhead, shift+k every joint, alt+k deletes
//              the selected joints' keys there; auto-key (the document's: every pose edit keys
//              what it changed); markers for the selected joints' keys (all keys when none is
//              selected), dragged in time; a marker's context menu sets the interpolation of
//              the segment it starts, or deletes it
//   onion      ghosted skeletons a few frames before (blue) and after (green) the playhead (o)
//   curves     the selected joints' channels over time, the three angles and the translation
//              where keyed: keys dragged in time and value, the curve following live; a key's
//              context menu sets its interpolation or deletes it
//   files      File > Load keyframes, Save keyframes (.keys), Apply motion (a BVH, glTF ...:
//              its first clip, retargeted onto the active character by joint names)
//
// Every key edit is a ClipEdit (app/document/clip_commands.hpp) through Document::perform,
// so it can be undone; a drag, press to release, is one edit.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/document/clip_commands.hpp"
#include "app/file_dialog.hpp"
#include "app/tools/tool.hpp"
#include "core/anim/clip_edit.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/retarget.hpp"
#include "core/anim/scene_player.hpp"
#include "core/pose/forward_kinematics.hpp"

namespace marionette::app {

namespace {

enum Action { PlayPause, PreviousFrame, NextFrame, ToStart, ToEnd, KeySelected, KeyAll, DeleteKeys, ToggleOnion };

const KeyBinding kKeys[] = {
    {GLFW_KEY_SPACE, 0, PlayPause, "space", "timeline: play / pause"},
    {GLFW_KEY_LEFT, 0, PreviousFrame, "left", "timeline: one frame back"},
    {GLFW_KEY_RIGHT, 0, NextFrame, "right", "timeline: one frame forward"},
    {GLFW_KEY_HOME, 0, ToStart, "home", "timeline: to the start"},
    {GLFW_KEY_END, 0, ToEnd, "end", "timeline: to the end"},
    {GLFW_KEY_K, 0, KeySelected, "k", "set a key on the selected joints at the playhead"},
    {GLFW_KEY_K, GLFW_MOD_SHIFT, KeyAll, "shift+k", "set a key on every joint at the playhead"},
    {GLFW_KEY_K, GLFW_MOD_ALT, DeleteKeys, "alt+k", "delete the selected joints' keys at the playhead"},
    {GLFW_KEY_O, 0, ToggleOnion, "o", "onion skins (ghosted poses before and after) on/off"},
};

const char* const kInterpolationNames[] = {"step", "linear", "spline", "cubic"};

constexpr ImU32 kRulerColor = IM_COL32(150, 150, 160, 255);
constexpr ImU32 kPlayheadColor = IM_COL32(235, 80, 60, 255);
constexpr ImU32 kKeyColor = IM_COL32(240, 200, 70, 255);
constexpr ImU32 kKeyPicked = IM_COL32(255, 255, 255, 255);
const ImU32 kChannelColors[] = {IM_COL32(230, 90, 90, 255),  IM_COL32(110, 200, 110, 255), IM_COL32(100, 150, 240, 255),
                                IM_COL32(240, 170, 120, 255), IM_COL32(170, 230, 150, 255), IM_COL32(150, 200, 250, 255)};
const char* const kChannelNames[] = {"rx", "ry", "rz", "tx", "ty", "tz"};

std::string shortTime(float t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", t);
    return text;
}

// A strip of the panel mapping time to x: [t0, t1] over [x0, x1].
struct TimeAxis {
    float x0, x1, t0, t1;
    float x(float t) const { return x0 + (t - t0) / (t1 - t0) * (x1 - x0); }
    float time(float px) const { return t0 + (px - x0) / (x1 - x0) * (t1 - t0); }
};

// A nice tick spacing for `span` seconds over `pixels`.
float tickStep(float span, float pixels) {
    const float target = span * 60.0f / std::max(pixels, 1.0f);  // about one tick per 60 px
    float step = 0.01f;
    for (float s : {0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.25f, 0.5f, 1.0f, 2.0f, 5.0f, 10.0f, 30.0f, 60.0f})
        if (s >= target) return s;
    return step * 1e4f;
}

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 color) {
    dl->AddQuadFilled(ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y), color);
}

class TimelineTool final : public Tool {
public:
    // Closed until there is something to play (a clip, a key set): then it opens itself once.
    TimelineTool() { open = false; }
    const char* name() const override { return "Timeline"; }
    PanelPlace panelPlace() const override { return PanelPlace::Window; }
    std::span<const KeyBinding> keys() const override { return kKeys; }
    bool busy() const override { return playing_; }

    void onKey(ToolContext& ctx, int action) override {
        Document& doc = ctx.document;
        const float frame = 1.0f / float(fps_);
        switch (action) {
            case PlayPause: togglePlay(ctx); break;
            case PreviousFrame: seek(ctx, snapToFrame(doc.time()) - frame); break;
            case NextFrame: seek(ctx, snapToFrame(doc.time()) + frame); break;
            case ToStart: seek(ctx, 0); break;
            case ToEnd: seek(ctx, end(doc)); break;
            case KeySelected: keyJoints(ctx, false); break;
            case KeyAll: keyJoints(ctx, true); break;
            case DeleteKeys: deleteKeysAt(ctx, doc.time()); break;
            case ToggleOnion: onion_ = !onion_; break;
        }
    }

    void drawMenu(ToolContext& ctx, Menu menu) override {
        if (menu != Menu::File) return;
        const bool have = ctx.document.activeInstance() >= 0;
        ImGui::Separator();
        if (ImGui::MenuItem("Load keyframes...", nullptr, false, have)) openDialog(ctx, FileDialogPurpose::LoadKeys);
        ctx.probe.item("menu:load-keys");
        if (ImGui::MenuItem("Save keyframes...", nullptr, false, have && clipOf(ctx))) openDialog(ctx, FileDialogPurpose::SaveKeys);
        ctx.probe.item("menu:save-keys");
        if (ImGui::MenuItem("Apply motion...", nullptr, false, have)) openDialog(ctx, FileDialogPurpose::ApplyMotion);
        ctx.probe.item("menu:apply-motion");
    }

    void update(ToolContext& ctx) override {
        Document& doc = ctx.document;
        if (playing_) {
            const float dt = std::min(ImGui::GetIO().DeltaTime, 0.25f) * speed_;
            float t = doc.time() + dt;
            const float e = end(doc);
            if (t > e) {
                if (loop_ && e > 0) t = std::fmod(t, e);
                else {
                    t = e;
                    playing_ = false;
                }
            }
            doc.setTime(t);
        }
        if (auto path = dialog_.draw()) onFileChosen(ctx, *path);
        if (doc.sceneRevision() != sceneRevision_) {
            sceneRevision_ = doc.sceneRevision();
            if (sceneIsAnimated(doc.scene()) && !opened_) open = opened_ = true;
        }
        report(ctx);
    }

    void drawPanel(ToolContext& ctx) override {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0) {
            ImGui::TextDisabled("the scene is empty");
            return;
        }
        placeOnce(ctx);
        drawTransport(ctx);
        drawStrip(ctx);
        if (showCurves_) drawCurves(ctx, active);
    }

    void drawOverlay(ToolContext& ctx, const Overlay& overlay) override {
        Document& doc = ctx.document;
        const Scene& scene = doc.scene();
        if (!onion_ || &overlay.pane().scene() != &scene) return;  // not over another pane's scene
        for (int i = 0; i < scene.size(); ++i) {
            const Instance& instance = scene.instances[i];
            if (!instance.visible || !instance.animation.clip) continue;
            const Affine place = instance.worldMatrix();
            for (int k = -onionFrames_; k <= onionFrames_; ++k) {
                if (k == 0) continue;
                const float t = doc.time() + float(k * onionStep_) / float(fps_);
                const InstanceAnimation& a = instance.animation;
                evaluateClip(*a.clip, instance.character().skeleton, clipTime(t - a.timeOffset, a.clip->duration, a.loop), ghost_);
                forwardKinematics(instance.character().skeleton, ghost_, world_);
                const float fade = 1.0f - float(std::abs(k) - 1) / float(onionFrames_ + 1);
                const ImU32 color = k < 0 ? IM_COL32(90, 150, 255, int(170 * fade)) : IM_COL32(110, 230, 120, int(170 * fade));
                const Skeleton& s = instance.character().skeleton;
                for (int j = 0; j < s.size(); ++j)
                    if (s.joint(j).parent >= 0)
                        overlay.line(place * world_[s.joint(j).parent].translation(), place * world_[j].translation(), color, 2.0f);
            }
        }
    }

private:
    // ---- what is shown ----------------------------------------------------------------------

    static const ClipPtr& clipOf(const ToolContext& ctx) {
        static const ClipPtr none;
        const int i = ctx.document.activeInstance();
        return i >= 0 ? ctx.document.instance(i).animation.clip : none;
    }

    // Where playing ends (and loops): the scene's motion's end, or the set length if longer;
    // 2 s for a scene with no motion yet.
    float end(const Document& doc) const {
        const float motion = sceneAnimationEnd(doc.scene());
        return std::max(motion > 0 ? motion : 2.0f, length_);
    }
    // What the strip shows: a little past the end, to scrub and drag keys beyond it. It holds
    // still while a key is dragged (moving the last key moves the end).
    float shownEnd(const Document& doc) const {
        if (dragKey_ || curveKey_) return frozenEnd_;
        const float e = end(doc);
        return std::max(e * 1.25f, e + 0.5f);
    }

    // The first time it is shown: along the bottom of the 3D view.
    void placeOnce(const ToolContext& ctx) {
        if (placed_ || ctx.panes.empty()) return;
        placed_ = true;
        float x0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
        for (const PaneView& p : ctx.panes) x0 = std::min(x0, p.rect().x0), x1 = std::max(x1, p.rect().x1), y1 = std::max(y1, p.rect().y1);
        ImGui::SetWindowPos(ImVec2(x0 + 8, y1 - kHeight - 8));
        ImGui::SetWindowSize(ImVec2(std::max(x1 - x0 - 16, 400.0f), kHeight));
    }
    static constexpr float kHeight = 128, kHeightWithCurves = 330;

    float snapToFrame(float t) const { return std::round(t * float(fps_)) / float(fps_); }

    // The selected joints of the active instance, in joint order.
    static std::vector<int> selectedJoints(const ToolContext& ctx) {
        const int active = ctx.document.activeInstance();
        std::vector<int> out;
        for (const JointRef& r : ctx.document.selection().joints())
            if (r.instance == active) out.push_back(r.joint);
        std::sort(out.begin(), out.end());
        return out;
    }
    // The joints whose keys the markers show and drag: the selected ones, or all when none is.
    static std::vector<int> shownJoints(const ToolContext& ctx) {
        std::vector<int> s = selectedJoints(ctx);
        if (!s.empty()) return s;
        const int active = ctx.document.activeInstance();
        for (int j = 0; active >= 0 && j < ctx.document.instance(active).character().skeleton.size(); ++j) s.push_back(j);
        return s;
    }

    void report(ToolContext& ctx) {
        const Document& doc = ctx.document;
        ctx.probe.state("time", shortTime(doc.time()));
        ctx.probe.state("playing", playing_ ? "yes" : "no");
        ctx.probe.state("autokey", doc.autoKey ? "on" : "off");
        ctx.probe.state("onion", onion_ ? "on" : "off");
        ctx.probe.state("timeline-dialog", dialog_.isOpen() ? "open" : "none");
        const ClipPtr& clip = clipOf(ctx);
        std::string times;
        if (clip)
            for (float t : keyTimes(*clip, shownJoints(ctx))) times += (times.empty() ? "" : ",") + shortTime(t);
        ctx.probe.state("keys", times.empty() ? "-" : times);
        ctx.probe.state("clip", clip ? clip->name + " " + std::to_string(clip->tracks.size()) + " tracks " + shortTime(clip->duration) + " s" : "-");
    }

    // ---- edits ----------------------------------------------------------------------------

    void seek(ToolContext& ctx, float t) { ctx.document.setTime(std::clamp(t, 0.0f, shownEnd(ctx.document))); }

    void togglePlay(ToolContext& ctx) {
        playing_ = !playing_;
        if (playing_ && ctx.document.time() >= end(ctx.document) && !loop_) ctx.document.setTime(0);
    }

    void edit(ToolContext& ctx, const char* label, Clip clip, std::uint64_t gesture = 0) {
        const int active = ctx.document.activeInstance();
        ClipPtr after = clip.tracks.empty() ? nullptr : std::make_shared<const Clip>(std::move(clip));
        ctx.document.perform(std::make_unique<ClipEdit>(label, ctx.document, active, std::move(after), gesture));
    }

    Clip currentClip(const ToolContext& ctx) const {
        const ClipPtr& c = clipOf(ctx);
        return c ? *c : Clip{"keys", 0, {}};
    }

    void keyJoints(ToolContext& ctx, bool all) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0) return;
        const std::vector<int> joints = all ? shownJointsAll(ctx) : selectedJoints(ctx);
        if (joints.empty()) {
            ctx.status.info("select a joint to key it (or shift+k for every joint)");
            return;
        }
        const Instance& instance = doc.instance(active);
        doc.sealHistory();
        edit(ctx, all ? "Key every joint" : "Key selected joints",
             setKeys(currentClip(ctx), instance.character().skeleton, joints, instance.pose(), doc.time()));
        open = opened_ = true;
        ctx.status.info("keyed " + std::to_string(joints.size()) + " joints at " + shortTime(doc.time()) + " s");
    }

    static std::vector<int> shownJointsAll(const ToolContext& ctx) {
        std::vector<int> s;
        const int active = ctx.document.activeInstance();
        for (int j = 0; active >= 0 && j < ctx.document.instance(active).character().skeleton.size(); ++j) s.push_back(j);
        return s;
    }

    void deleteKeysAt(ToolContext& ctx, float time) {
        if (!clipOf(ctx)) return;
        const std::vector<int> joints = shownJoints(ctx);
        ctx.document.sealHistory();
        edit(ctx, "Delete key", deleteKeys(currentClip(ctx), joints, time));
    }

    // ---- files --------------------------------------------------------------------------

    void openDialog(ToolContext& ctx, FileDialogPurpose purpose) {
        const int active = ctx.document.activeInstance();
        const std::string& keysPath = ctx.document.record(active).keysPath;
        const std::string name = ctx.document.instance(active).name + ".keys";
        dialog_.open(purpose, purpose == FileDialogPurpose::ApplyMotion ? std::string() : keysPath.empty() ? name : keysPath);
    }

    void onFileChosen(ToolContext& ctx, const std::string& path) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        if (active < 0) return;
        std::optional<std::string> error;
        if (dialog_.purpose() == FileDialogPurpose::SaveKeys) error = doc.saveKeys(active, path);
        else if (dialog_.purpose() == FileDialogPurpose::LoadKeys) error = doc.loadKeys(active, path);
        else error = applyMotion(ctx, path);
        if (error) {
            dialog_.showError(*error);
            return;
        }
        dialog_.close();
        ctx.status.info(std::string(dialog_.purpose() == FileDialogPurpose::SaveKeys ? "saved " : "loaded ") + path);
    }

    // A motion file's first clip on the active character: as it is for the same joints,
    // retargeted by joint names otherwise.
    std::optional<std::string> applyMotion(ToolContext& ctx, const std::string& path) {
        Document& doc = ctx.document;
        const int active = doc.activeInstance();
        const Instance& instance = doc.instance(active);
        ClipPtr clip;
        try {
            AssetSpec spec = AssetSpec::fromArgument(path);
            spec.clipsFor = instance.characterPtr();
            const Asset asset = loadAsset(spec);
            if (asset.clips.empty()) return path + " has no clips";
            clip = asset.clips.front();
            if (!asset.characters.empty())
                clip = clipOnto(clip, asset.characters.front()->skeleton, instance.character().skeleton);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        doc.sealHistory();
        doc.perform(std::make_unique<ClipEdit>("Apply motion " + std::filesystem::path(path).filename().string(), doc, active, clip));
        doc.sealHistory();
        return std::nullopt;
    }

    // ---- the panel ------------------------------------------------------------------------

    void drawTransport(ToolContext& ctx) {
        Document& doc = ctx.document;
        if (ImGui::Button("|<")) onKey(ctx, ToStart);
        ImGui::SameLine();
        if (ImGui::Button("<")) onKey(ctx, PreviousFrame);
        ImGui::SameLine();
        if (ImGui::Button(playing_ ? "Pause" : "Play", ImVec2(60, 0))) togglePlay(ctx);
        ctx.probe.item("button:play");
        ImGui::SameLine();
        if (ImGui::Button(">")) onKey(ctx, NextFrame);
        ImGui::SameLine();
        if (ImGui::Button(">|")) onKey(ctx, ToEnd);
        ImGui::SameLine();
        float t = doc.time();
        ImGui::SetNextItemWidth(90);
        if (ImGui::DragFloat("##time", &t, 0.01f, 0.0f, shownEnd(doc), "%.3f s")) seek(ctx, t);
        ImGui::SameLine();
        ImGui::Text("frame %d", int(std::lround(doc.time() * fps_)));
        ImGui::SameLine();
        float length = end(doc);
        ImGui::SetNextItemWidth(70);
        if (ImGui::DragFloat("length", &length, 0.05f, 0.1f, 3600.0f, "%.2f s")) length_ = std::clamp(length, 0.1f, 3600.0f);
        ImGui::SameLine();
        ImGui::Checkbox("Loop", &loop_);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(70);
        ImGui::InputInt("fps", &fps_, 0);
        fps_ = std::clamp(fps_, 1, 240);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60);
        ImGui::DragFloat("speed", &speed_, 0.01f, 0.05f, 8.0f, "%.2fx");
        speed_ = std::clamp(speed_, 0.05f, 8.0f);

        if (ImGui::Button("Key (k)")) onKey(ctx, KeySelected);
        ctx.probe.item("button:key");
        ImGui::SameLine();
        if (ImGui::Button("Key all (shift+k)")) onKey(ctx, KeyAll);
        ImGui::SameLine();
        if (ImGui::Button("Delete key (alt+k)")) onKey(ctx, DeleteKeys);
        ImGui::SameLine();
        ImGui::Checkbox("Auto-key", &doc.autoKey);
        ctx.probe.item("check:autokey");
        ImGui::SameLine();
        ImGui::Checkbox("Onion skins (o)", &onion_);
        ctx.probe.item("check:onion");
        if (onion_) {
            ImGui::SameLine();
            ImGui::SetNextItemWidth(60);
            ImGui::SliderInt("ghosts", &onionFrames_, 1, 5);
            ImGui::SameLine();
            ImGui::SetNextItemWidth(60);
            ImGui::SliderInt("every", &onionStep_, 1, 10, "%d frames");
        }
        ImGui::SameLine();
        if (ImGui::Checkbox("Curves", &showCurves_)) {  // room for them, or none
            const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
            const float h = showCurves_ ? kHeightWithCurves : kHeight;
            ImGui::SetWindowPos(ImVec2(pos.x, pos.y + size.y - h));
            ImGui::SetWindowSize(ImVec2(size.x, h));
        }
        ctx.probe.item("check:curves");
    }

    // The strip: a ruler, the key markers of the shown joints, the playhead. Click or drag
    // on it to scrub; drag a marker to move those keys; right-click a marker for its menu.
    void drawStrip(ToolContext& ctx) {
        Document& doc = ctx.document;
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        const float width = std::max(ImGui::GetContentRegionAvail().x, 100.0f), height = 44.0f;
        ImGui::InvisibleButton("##strip", ImVec2(width, height), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
        ctx.probe.item("timeline");
        const TimeAxis axis{p0.x + 8, p0.x + width - 8, 0.0f, shownEnd(doc)};
        dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(30, 32, 38, 255), 3.0f);
        // Past the end: shaded.
        dl->AddRectFilled(ImVec2(axis.x(end(doc)), p0.y), ImVec2(p0.x + width, p0.y + height), IM_COL32(20, 20, 24, 255), 3.0f);
        const float step = tickStep(axis.t1 - axis.t0, axis.x1 - axis.x0);
        for (float t = 0; t <= axis.t1 + 1e-4f; t += step) {
            const float x = axis.x(t);
            dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p0.y + 8), kRulerColor);
            char label[16];
            std::snprintf(label, sizeof label, step < 0.1f ? "%.2f" : "%.1f", t);
            dl->AddText(ImVec2(x + 2, p0.y), kRulerColor, label);
        }

        const ClipPtr& clip = clipOf(ctx);
        const std::vector<int> joints = shownJoints(ctx);
        const std::vector<float> times = clip ? keyTimes(*clip, joints) : std::vector<float>{};
        const float keyY = p0.y + height * 0.65f;
        const ImVec2 mouse = ImGui::GetMousePos();
        int hovered = -1;
        for (std::size_t i = 0; i < times.size(); ++i)
            if (std::abs(mouse.x - axis.x(times[i])) < 6 && std::abs(mouse.y - keyY) < 9 && ImGui::IsItemHovered()) hovered = int(i);
        for (std::size_t i = 0; i < times.size(); ++i) {
            const bool picked = dragKey_ && std::abs(times[i] - dragFrom_) < kKeyTimeTolerance;
            diamond(dl, ImVec2(axis.x(times[i]), keyY), int(i) == hovered || picked ? 7.0f : 5.5f, picked ? kKeyPicked : kKeyColor);
        }
        const float px = axis.x(doc.time());
        dl->AddLine(ImVec2(px, p0.y), ImVec2(px, p0.y + height), kPlayheadColor, 2.0f);

        // Press: on a marker, a key drag; elsewhere, scrubbing.
        if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
            frozenEnd_ = shownEnd(doc);
            dragKey_ = hovered >= 0;
            if (dragKey_) {
                dragFrom_ = times[hovered];
                dragGesture_ = doc.newGesture();
                doc.sealHistory();
            }
        }
        if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            const float t = std::clamp(snapToFrame(axis.time(mouse.x)), 0.0f, axis.t1);
            if (dragKey_) {
                if (std::abs(t - dragFrom_) > kKeyTimeTolerance) {
                    const Clip moved = moveKeys(currentClip(ctx), joints, dragFrom_, t);
                    const std::vector<float> after = keyTimes(moved, joints);
                    edit(ctx, "Move key", moved, dragGesture_);
                    // Where the key ended up (it stops short of its neighbours).
                    float landed = dragFrom_, best = 1e30f;
                    for (float a : after)
                        if (std::abs(a - t) < best) best = std::abs(a - t), landed = a;
                    dragFrom_ = landed;
                }
            } else {
                seek(ctx, t);
            }
        }
        if (ImGui::IsItemDeactivated()) {
            if (dragKey_) doc.sealHistory();
            dragKey_ = false;
        }
        // The context menu of a marker: the interpolation of the segments it starts, delete.
        if (hovered >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
            menuTime_ = times[hovered];
            ImGui::OpenPopup("key menu");
        }
        if (ImGui::BeginPopup("key menu")) {
            keyMenu(ctx, joints, menuTime_);
            ImGui::EndPopup();
        }
        ctx.probe.state("strip", std::to_string(int(axis.x0)) + " " + std::to_string(int(axis.x1)) + " " +
                                     std::to_string(int(keyY)) + " " + shortTime(axis.t1));
    }

    void keyMenu(ToolContext& ctx, const std::vector<int>& joints, float time) {
        const ClipPtr& clip = clipOf(ctx);
        if (!clip) return;
        ImGui::TextDisabled("key at %.3f s", time);
        Interpolation now = Interpolation::Spline;
        for (int j : joints)
            if (keyInterpolation(*clip, j, time, now)) break;
        for (Interpolation how : {Interpolation::Step, Interpolation::Linear, Interpolation::Spline}) {
            if (ImGui::MenuItem(kInterpolationNames[int(how)], nullptr, now == how)) {
                ctx.document.sealHistory();
                edit(ctx, "Interpolation", setInterpolation(*clip, joints, time, how));
            }
            ctx.probe.item(std::string("interp:") + kInterpolationNames[int(how)]);
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Delete key")) deleteKeysAt(ctx, time);
        ctx.probe.item("menu:delete-key");
    }

    // ---- the curve editor ------------------------------------------------------------------

    struct CurveKey {
        int joint;
        CurveChannel channel;
        float time;
    };

    void drawCurves(ToolContext& ctx, int active) {
        Document& doc = ctx.document;
        const ClipPtr& clip = clipOf(ctx);
        const std::vector<int> joints = selectedJoints(ctx);
        if (!clip || joints.empty()) {
            ImGui::TextDisabled(clip ? "select joints to see their curves" : "no keys yet: k sets one");
            return;
        }
        const Skeleton& skeleton = doc.instance(active).character().skeleton;
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        const float width = std::max(ImGui::GetContentRegionAvail().x, 100.0f);
        const float height = std::max(ImGui::GetContentRegionAvail().y - 4, 120.0f);
        ImGui::InvisibleButton("##curves", ImVec2(width, height), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
        ctx.probe.item("curves");
        const TimeAxis axis{p0.x + 8, p0.x + width - 8, 0.0f, shownEnd(doc)};
        dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(24, 26, 30, 255), 3.0f);

        // The curves, sampled a few pixels apart; the value range fits them (not while dragging).
        struct Curve {
            int joint;
            CurveChannel channel;
            std::vector<ImVec2> samples;  // (time, value)
        };
        std::vector<Curve> curves;
        float lo = 1e30f, hi = -1e30f;
        const int samples = std::max(2, int((axis.x1 - axis.x0) / 3));
        for (int j : joints)
            for (int c = 0; c < 6; ++c) {
                const auto channel = static_cast<CurveChannel>(c);
                if (!hasCurve(*clip, j, channel)) continue;
                Curve curve{j, channel, {}};
                Vec3 hint = Vec3::Zero();
                for (int i = 0; i <= samples; ++i) {
                    const float t = axis.t0 + (axis.t1 - axis.t0) * float(i) / float(samples);
                    const float v = curveValue(*clip, skeleton, j, channel, t, hint, &hint);
                    curve.samples.emplace_back(t, v);
                    lo = std::min(lo, v), hi = std::max(hi, v);
                }
                curves.push_back(std::move(curve));
            }
        if (!curveKey_) {
            if (hi - lo < 0.2f) lo -= 0.1f, hi += 0.1f;
            const float pad = 0.08f * (hi - lo);
            valueLo_ = lo - pad, valueHi_ = hi + pad;
        }
        const auto y = [&](float v) { return p0.y + height - 6 - (v - valueLo_) / (valueHi_ - valueLo_) * (height - 12); };
        const auto value = [&](float py) { return valueLo_ + (p0.y + height - 6 - py) / (height - 12) * (valueHi_ - valueLo_); };
        if (valueLo_ < 0 && valueHi_ > 0) dl->AddLine(ImVec2(axis.x0, y(0)), ImVec2(axis.x1, y(0)), IM_COL32(70, 70, 80, 255));
        char range[32];
        std::snprintf(range, sizeof range, "%.3f", valueHi_);
        dl->AddText(ImVec2(axis.x1 - ImGui::CalcTextSize(range).x, p0.y + 2), kRulerColor, range);
        std::snprintf(range, sizeof range, "%.3f", valueLo_);
        dl->AddText(ImVec2(axis.x1 - ImGui::CalcTextSize(range).x, p0.y + height - ImGui::GetTextLineHeight() - 2), kRulerColor, range);
        dl->AddLine(ImVec2(axis.x(doc.time()), p0.y), ImVec2(axis.x(doc.time()), p0.y + height), kPlayheadColor, 1.5f);

        const ImVec2 mouse = ImGui::GetMousePos();
        std::optional<CurveKey> hovered;
        float legendX = p0.x + 8;
        for (const Curve& curve : curves) {
            const ImU32 color = kChannelColors[int(curve.channel)];
            std::vector<ImVec2> points;
            for (const ImVec2& s : curve.samples) points.emplace_back(axis.x(s.x), y(s.y));
            dl->AddPolyline(points.data(), int(points.size()), color, 0, 1.5f);
            Vec3 hint = Vec3::Zero();
            for (float t : keyTimes(*clip, std::span<const int>(&curve.joint, 1))) {
                const float v = curveValue(*clip, skeleton, curve.joint, curve.channel, t, hint, &hint);
                const ImVec2 at(axis.x(t), y(v));
                const bool over = ImGui::IsItemHovered() && std::abs(mouse.x - at.x) < 5 && std::abs(mouse.y - at.y) < 5;
                if (over) hovered = CurveKey{curve.joint, curve.channel, t};
                ctx.probe.state("curvekey:" + skeleton.joint(curve.joint).name + "." + kChannelNames[int(curve.channel)] + ":" +
                                    shortTime(t),
                                std::to_string(int(at.x)) + " " + std::to_string(int(at.y)));
                dl->AddRectFilled(ImVec2(at.x - 3.5f, at.y - 3.5f), ImVec2(at.x + 3.5f, at.y + 3.5f), over ? kKeyPicked : color);
            }
            const std::string label = skeleton.joint(curve.joint).name + "." + kChannelNames[int(curve.channel)];
            dl->AddText(ImVec2(legendX, p0.y + 2), color, label.c_str());
            legendX += ImGui::CalcTextSize(label.c_str()).x + 12;
        }
        if (hovered) {
            const float v = curveValue(*clip, skeleton, hovered->joint, hovered->channel, hovered->time);
            ctx.probe.state("curve-hover", skeleton.joint(hovered->joint).name + "." + kChannelNames[int(hovered->channel)] +
                                               " " + shortTime(hovered->time) + " " + shortTime(v));
        }

        // Drag a key in time and value: one edit from press to release.
        if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && hovered) {
            frozenEnd_ = shownEnd(doc);
            curveKey_ = hovered;
            dragGesture_ = doc.newGesture();
            doc.sealHistory();
        }
        if (curveKey_ && ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            const float t = std::clamp(snapToFrame(axis.time(mouse.x)), 0.0f, axis.t1);
            const Clip moved = setCurveKey(*clip, skeleton, curveKey_->joint, curveKey_->channel, curveKey_->time, t, value(mouse.y));
            // Where the key landed (it stops short of its neighbours).
            float landed = curveKey_->time, best = 1e30f;
            for (float a : keyTimes(moved, std::span<const int>(&curveKey_->joint, 1)))
                if (std::abs(a - t) < best) best = std::abs(a - t), landed = a;
            edit(ctx, "Edit curve key", moved, dragGesture_);
            curveKey_->time = landed;
        }
        if (ImGui::IsItemDeactivated()) {
            if (curveKey_) doc.sealHistory();
            curveKey_.reset();
        }
        if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
            menuKey_ = hovered;
            ImGui::OpenPopup("curve key menu");
        }
        if (ImGui::BeginPopup("curve key menu")) {
            if (menuKey_) {
                const int j = menuKey_->joint;
                keyMenu(ctx, std::vector<int>{j}, menuKey_->time);
            }
            ImGui::EndPopup();
        }
    }

    FileDialog dialog_;
    bool playing_ = false, loop_ = true, onion_ = false, showCurves_ = false;
    int fps_ = 30, onionFrames_ = 2, onionStep_ = 3;
    float speed_ = 1.0f, length_ = 0.0f;
    bool placed_ = false, opened_ = false;
    std::uint64_t sceneRevision_ = 0;
    // A marker drag on the strip: the keys' time as it is now.
    bool dragKey_ = false;
    float dragFrom_ = 0, menuTime_ = 0;
    std::uint64_t dragGesture_ = 0;
    std::optional<CurveKey> curveKey_, menuKey_;
    float valueLo_ = -1, valueHi_ = 1, frozenEnd_ = 1;
    Pose ghost_;
    AffineList world_;
};

}  // namespace

std::unique_ptr<Tool> makeTimelineTool() { return std::make_unique<TimelineTool>(); }

}  // namespace marionette::app
