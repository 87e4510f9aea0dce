// The viewer's document: a scene (instances sharing characters), the selection, and the undo
// history. No GL and no window, so every rule a user relies on is tested without a screen.
//
// Every change to the scene goes through perform(command) and lands on the history (Ctrl+Z
// undoes it); the mutators under "for commands" are what commands call from apply() and
// revert(), and nothing else calls them. Selecting is not an edit.
//
// "Modified" compares content, not history: the document is modified when an instance's
// pose differs from the pose it was opened or last saved with, or when the list of instances
// (which characters, names, placements, methods, visibility) differs from the one opened or
// last saved. After `r`, or after the sliders return to the saved values, nothing is unsaved.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/document/command.hpp"
#include "app/document/history.hpp"
#include "app/document/selection.hpp"
#include "core/anim/scene_player.hpp"
#include "core/io/asset_spec.hpp"
#include "core/scene/scene.hpp"

namespace marionette::app {

// What the document knows of an instance besides the instance itself.
struct InstanceRecord {
    Pose savedPose;        // the pose as opened, loaded or last saved: "modified" compares with it
    std::string posePath;  // the pose file it was last loaded from or saved to; empty if none
    // The clip (Instance::animation.clip) as opened, loaded or last saved. An instance that
    // plays a clip is modified when its clip is another than this one, not when playing moves
    // its pose; keysPath is the keyframe file it was last loaded from or saved to.
    ClipPtr savedClip{};
    std::string keysPath{};

    // modified() is asked every frame; a pose is compared again only when it changed.
    mutable std::uint64_t comparedRevision = 0;
    mutable bool differs = false;
};

// The parts of an instance that a scene file would save, apart from its pose.
struct InstanceLayout {
    const Character* character = nullptr;
    std::string name;
    Placement placement;
    const SkinningMethod* method = nullptr;
    bool visible = true;
    friend bool operator==(const InstanceLayout&, const InstanceLayout&);
};

class Document {
public:
    // A scene of one instance of `character`, in its rest pose (or playing `clip`, posed at
    // time 0), with nothing to save.
    Document(CharacterPtr character, std::string sourceLabel, ClipPtr clip = nullptr);

    // ---- reading ------------------------------------------------------------------------
    const Scene& scene() const { return state_.scene; }
    int instanceCount() const { return state_.scene.size(); }
    const Instance& instance(int i) const { return state_.scene.instances.at(i); }
    const InstanceRecord& record(int i) const { return state_.records.at(i); }
    // What the scene was opened from, for the title and the file dialogs.
    const std::string& sourceLabel() const { return state_.sourceLabel; }
    // Changes whenever the list of instances changes (open, insert, remove, a character
    // replaced): tools that keep something per instance rebuild it then.
    std::uint64_t sceneRevision() const { return sceneRevision_; }

    const Selection& selection() const { return state_.selection; }
    Selection& selection() { return state_.selection; }
    // The selection's instance, or the first; -1 when the scene is empty.
    int activeInstance() const;

    // ---- saved or not ---------------------------------------------------------------------
    bool modified() const;
    bool poseModified(int instance) const;
    // Everything as it is now counts as saved (after a scene file is written).
    void markSaved();

    // ---- editing ------------------------------------------------------------------------
    // Applies `command` and records it (merged into the last edit if that one takes it).
    void perform(std::unique_ptr<Command> command);
    bool undo();
    bool redo();
    const History& history() const { return history_; }
    // The end of a gesture: the next command is a new edit even if it could merge.
    void sealHistory() { history_.seal(); }
    // A fresh token for the commands of one gesture (PoseEdit merges only within one).
    std::uint64_t newGesture() { return ++gesture_; }

    // File actions. On failure nothing changes and the message is returned.
    // Opening is undoable (Undo "Open Model1" brings back the scene, pose and selection
    // before it): a model dropped on the window by mistake costs nothing.
    std::optional<std::string> openModel(const AssetSpec& source);
    // `clip`: what the instance plays (a BVH's motion), posed at time().
    void openCharacter(CharacterPtr character, std::string sourceLabel, ClipPtr clip = nullptr);
    // Loading a pose is an edit (undoable) that also makes the file the instance's saved pose.
    std::optional<std::string> loadPose(int instance, const std::string& path);
    // Saving is not an edit: the pose becomes the saved one.
    std::optional<std::string> savePose(int instance, const std::string& path);

    // ---- animation (the timeline) -------------------------------------------------------------
    // The playhead, seconds of scene time. Not an edit, like the selection: setting it poses
    // every instance that plays a clip (Instance::animation) at that time. Playing and
    // scrubbing go through here; editing the clips goes through commands (clip_commands.hpp).
    float time() const { return time_; }
    void setTime(float time);
    // Poses `instance` (every animated one when -1) at time() from its clip: after a clip changed.
    void resample(int instance = -1);
    // Auto-key: while on, every PoseEdit performed (a slider drag, an IK drag, reset) also
    // keys the joints it changes at time() on the instance's clip, in one undoable edit.
    bool autoKey = false;
    // Keyframes as files: the active clip of `instance` as .keys (saving is not an edit; the
    // clip becomes the saved one), and a .keys file as its clip (an edit, undoable).
    std::optional<std::string> saveKeys(int instance, const std::string& path);
    std::optional<std::string> loadKeys(int instance, const std::string& path);

    // ---- for commands (apply/revert), and only for them ------------------------------------
    struct State {
        Scene scene;
        std::vector<InstanceRecord> records;  // one per instance
        Selection selection;
        std::string sourceLabel;
        std::vector<InstanceLayout> savedLayout;  // one per instance, as opened or saved
    };
    Instance& instanceForEdit(int i) { return state_.scene.instances.at(i); }
    InstanceRecord& recordForEdit(int i) { return state_.records.at(i); }
    void insertInstance(int at, Instance instance, InstanceRecord record);
    std::pair<Instance, InstanceRecord> removeInstance(int at);
    // Replaces a whole instance (e.g. with one of another character); its record stays.
    void replaceInstance(int at, Instance instance);
    void swapState(State& other);
    // A state for a new scene: one instance per character, everything saved.
    static State freshState(std::vector<CharacterPtr> characters, std::string sourceLabel);

private:
    State state_;
    History history_;
    std::uint64_t sceneRevision_ = 1;
    std::uint64_t gesture_ = 0;
    float time_ = 0;
    ScenePlayer player_;
};

// Bitwise equality of placements.
bool samePlacement(const Placement& a, const Placement& b);
// The layout entry of an instance as it is now.
InstanceLayout layoutOf(const Instance& instance);

}  // namespace marionette::app
